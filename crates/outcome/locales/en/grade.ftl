# The grader's messages to students, in English. Every identifier here must exist in every other
# language's grade.ftl with the same arguments (a test checks it).

## Read stage
read-not-found = { $file }: the file cannot be read ({ $reason }); check the path
read-not-utf8 = { $file }:{ $line }:{ $column }: the file is not UTF-8 text; save it as UTF-8 and hand it in again
read-empty = { $file }: the file is empty; start from templates/{ $model }.wgsl
read-too-large = { $file }: the file is { $bytes } bytes, over the limit of { $limit } bytes; a shader is a few KB — hand in only the shader
read-not-regular = { $file }: not a regular file ({ $kind }); hand in a .wgsl file

## Validate stage
validate-error = { $file }:{ $line }:{ $column }: the shader is not valid WGSL: { $what }
validate-error-nowhere = { $file }: the shader is not valid WGSL: { $what }
validate-too-large = { $file }: { $bytes } bytes of WGSL is more than this grader parses ({ $limit } bytes); hand in only the shader

## Interface stage (static checks and the contract)
# One message per problem of the shaders crate (`lint-{id}`, `interface-{id}`), its fields as arguments:
# an absent field is `none`, a stage is vertex, fragment, compute or other.
lint-loop-never-ends = { $file }:{ $line }:{ $column }: this loop never ends: nothing in it leaves the loop (no `break`, `break if`, `return` or `discard` can be reached), so on a GPU `{ $function }` would never finish; give the loop a condition that becomes false
lint-loop-too-long = { $file }:{ $line }:{ $column }: this loop can run up to { $iterations } times for every vertex or pixel (counting the loops around it and those in the functions it calls), but a shader may run at most { $limit }, so on a real GPU `{ $function }` would take far too long (a software renderer cuts such loops short, so the images may even look right); loop only over the lights in use: `for (var j = 0u; j < lighting.count; j++)`
lint-loop-bound-unknown = { $file }:{ $line }:{ $column }: shadecheck cannot tell how many times this loop runs, so on a real GPU `{ $function }` might never finish; write it as `for (var j = 0u; j < lighting.count; j++)`: a counter changed only by its own step (`j++`), compared with a constant or `lighting.count`, so that shadecheck can see it runs at most { $limit } times for every vertex or pixel
lint-function-memory-too-large = { $file }:{ $line }:{ $column }: the variables of `{ $function }` take { $bytes } bytes for every vertex or pixel (`{ $variable }` is the largest), but a shader may use at most { $limit }; make the array smaller
lint-override-without-value = { $file }:{ $line }:{ $column }: `override { $name }` has no value, and the renderer sets none, so the shader could not run; give it one (`override { $name }: u32 = 4u;`) or make it a `const`
lint-private-memory-too-large = { $file }:{ $line }:{ $column }: the `var<private>` variables take { $bytes } bytes for every vertex or pixel (`{ $variable }` is the largest), but a shader may use at most { $limit }; make the array smaller
interface-missing-entry-point = { $file }: the { $stage ->
    [vertex] vertex shader
   *[other] fragment shader
  } must be the entry point `{ $stage ->
    [vertex] @vertex
    [fragment] @fragment
    [compute] @compute
   *[other] (another stage)
  } fn { $name }`; none is declared
interface-wrong-stage = { $file }: `{ $name }` must be declared with { $expected ->
    [vertex] @vertex
    [fragment] @fragment
    [compute] @compute
   *[other] (another stage)
  } (it is declared with { $found ->
    [vertex] @vertex
    [fragment] @fragment
    [compute] @compute
   *[other] (another stage)
  })
interface-missing-uniform = { $file }: the uniform block `{ $block }` must be declared as `@group({ $group }) @binding({ $binding }) var<uniform>` (copy the declaration from shaders/contract.wgsl)
interface-not-uniform = { $file }: @group({ $group }) @binding({ $binding }) must be the uniform `var<uniform>` of type `{ $block }`, not `var<{ $found }>`
interface-wrong-layout = { $file }: the uniform at @group({ $group }) @binding({ $binding }) must have the layout of the contract's `{ $block }` (copy the struct from shaders/contract.wgsl): { $detail }
interface-unexpected-binding = { $file }: @group({ $group }) @binding({ $binding }) (`{ $type }`) is not in the contract: the renderer only provides the uniforms at @group(0) @binding(0), (1) and (2); remove it
interface-missing-attribute = { $file }: the vertex shader must read the per-vertex { $attribute } attribute at @location({ $location }) (the lecture's { $attribute } ARRAY BUFFER)
interface-wrong-attribute-type = { $file }: the { $attribute } attribute at @location({ $location }) must be read as `vec3<f32>`, not `{ $found }`
interface-unexpected-attribute = { $file }: the vertex shader reads an attribute at @location({ $location }) (`{ $type }`), but the only ARRAY BUFFERs are the position at @location(0) and the normal at @location(1)
interface-missing-clip-position = { $file }: the vertex shader must write the clip-space position to an output marked `@builtin(position)`
interface-varying-not-written = { $file }: the fragment shader reads the varying @location({ $location }) (`{ $fragment }`), but the vertex shader does not write it: every varying must be written by `vs_main`
interface-varying-type-mismatch = { $file }: the varying @location({ $location }) is written by the vertex shader as `{ $vertex }` but read by the fragment shader as `{ $fragment }`: both sides must use the same type
interface-wrong-colour-output = { $file }: the fragment shader must return the colour as `@location(0) vec4<f32>` (alpha 1){ $found ->
    [none] ; it returns nothing at @location(0)
   *[other] , not `{ $found }`
  }
interface-wrong-member-name = { $file }: in the uniform `{ $block }` at @group({ $group }) @binding({ $binding }), { $found-belongs-at ->
    [none] the field at byte { $offset } must be called `{ $expected }`{ $meaning ->
        [none] {""}
       *[other] {" "}({ $meaning })
      }, not `{ $found }` (copy the struct from shaders/contract.wgsl)
   *[other] byte { $offset } holds `{ $found }`, but the contract puts `{ $expected }`{ $meaning ->
        [none] {""}
       *[other] {" "}({ $meaning })
      } there and `{ $found }` at byte { $found-belongs-at }: `{ $expected }` and `{ $found }` are in each other's place (copy the struct from shaders/contract.wgsl)
  }
interface-wrong-member-type = { $file }: in the uniform `{ $block }` at @group({ $group }) @binding({ $binding }), `{ $member }`{ $meaning ->
    [none] {""}
   *[other] {" "}({ $meaning })
  } must be `{ $expected }`, not `{ $found }`: the renderer writes it as `{ $expected }` (copy the struct from shaders/contract.wgsl)
interface-uniform-not-bound = { $file }: `{ $name }` is declared as a `{ $kind }`, so the values the renderer sets for each scene never reach it: the { $block-lowercase } must be the uniform `@group({ $group }) @binding({ $binding }) var<uniform> { $variable }: { $block }` (copy the declaration from shaders/contract.wgsl)
interface-colour-at-wrong-location = { $file }: the fragment shader returns its colour at @location({ $location }) (`{ $type }`), but the renderer reads the colour only from @location(0): declare it as `-> @location(0) vec4<f32>`
# Any other problem, already in words (`what`).
interface-problem = { $file }: { $what }

## Scenes
scene-pass = passed: max error { $error } within the tolerance { $tolerance }
scene-pass-reading = passed with the contract's { $reading } Phong reading: max error { $error } within { $tolerance }
scene-note-canvas = on a WebGL canvas this scene would look right: every difference is in colour values below 0 or above 1 (or NaN), which an 8-bit canvas clamps away. The colour equation never gives such values here, so the scene still fails: clamp each term where the lecture does (max(N·L, 0), max(R·E, 0))
scene-fail = max error { $error } at pixel ({ $x }, { $y }) is { $ratio } times the tolerance { $tolerance }
scene-fail-exempt = { $count ->
    [one] 1 pixel on an edge has
   *[other] { $count } pixels on an edge have
  } the wrong colour: at ({ $x }, { $y }) it is off by { $error }, over the tolerance { $tolerance } (a pixel on an edge may be drawn or not, but where it is drawn its colour must be right)
scene-fail-coverage = the image covers other pixels than the reference: { $count ->
    [one] 1 pixel differs
   *[other] { $count } pixels differ
  } in coverage
nonfinite-pixels = { $count ->
    [one] 1 pixel is
   *[other] { $count } pixels are
  } NaN or infinite (the first at x = { $x }, y = { $y })
scene-timed-out = timed out in scene { $scene } after { $seconds } s (the limit for the whole submission); check that every loop ends
scene-not-run = not rendered: the time ran out before this scene
scene-error = could not be rendered: { $what }

## Overall
summary-passed = all { $total } scenes pass: { $score } of { $max } points
summary-failed = { $passed } of { $total } scenes pass: { $score } of { $max } points
summary-rejected = rejected before rendering: { $count ->
    [one] 1 problem
   *[other] { $count } problems
  } to fix (the first: { $first })
summary-timed-out-early = timed out after { $seconds } s before any scene was rendered (while the shader was read, translated and checked, or the scenes loaded); no scene passes
summary-timed-out = timed out in scene { $scene } after { $seconds } s; { $passed } of { $total } scenes pass
summary-tool-error = the grader could not grade this submission: { $what }
summary-not-done = this looks unfinished (it still renders what the template renders): { $passed } of { $total } scenes pass

## Hints
hint-mistake = the images match this mistake: { $name } (distance { $distance }, against { $reference } from the correct images)
hint-mistake-likely = the images look most like this mistake, but it does not explain everything: { $name } (distance { $distance }, against { $reference } from the correct images)
hint-or-equally = {" "}— or, giving the very same images: { $other }
hint-mistakes = the images match these two mistakes made together: { $name } (distance { $distance }, against { $reference } from the correct images)
hint-mistakes-likely = the images look most like these two mistakes made together, but they do not explain everything: { $name } (distance { $distance }, against { $reference } from the correct images)
hint-two-mistakes = { $first }, and also { $second }
hint-two-mistakes-advice = { $first }; and then { $second }
hint-wrong-model = these are { $submitted } images, but { $expected } shading was asked for
hint-wrong-model-advice = { $expected ->
    [phong] Phong shading computes the colour per fragment: pass the eye-space position and the normal as varyings and light each fragment with the renormalized normal
   *[gouraud] Gouraud shading computes the colour per vertex: light each vertex in vs_main and pass the colour as the varying
  }
hint-unfinished = the images show the ambient term alone: the lights (the Lambert diffuse and Phong specular terms) are not computed yet
hint-unfinished-advice = follow the TODOs of templates/{ $model }.wgsl: for each light j < lighting.count, add C_m,d * C_l,d * max(n·l, 0) and the specular term, scaled by the attenuation
hint-rounding = every failing scene is ill-conditioned for 32-bit arithmetic, and your images are as close to the reference as rounding can explain: no mistake is named
hint-rounding-advice = nothing to fix on these scenes: their failure is the GPU's rounding (see each scene's note); grade on the catalog's scenes, or ask your instructor
hint-term = no known mistake explains the images; the { $term } term looks scaled by { $factor } (the rest fits)
hint-term-advice = { $term ->
    [ambient] check the ambient term C_a * I_a (material.ambient times lighting.ambient)
    [diffuse] check the Lambert term C_m,d * C_l,d * max(n·l, 0): the normal, the light vector l and the colours
   *[specular] { $reflection ->
        [blinn-phong] check Blinn's specular term C_m,s * C_l,s * max(n·h, 0)^n with h = normalize(l + e), e = normalize(−p)
       *[other] check the Phong specular term C_m,s * C_l,s * max(r·e, 0)^n with r = 2(n·l)n − l, e = normalize(−p)
    }
  }
hint-term-missing = no known mistake explains the images; they have no { $term } term (the rest fits), which the { $reflection } model has
hint-term-extra = no known mistake explains the images; they hold a { $term } term (×{ $factor } of the contract's) that the { $reflection } model does not have
hint-term-extra-advice = the assignment's model has no { $term } term: remove it from your colour equation
hint-unexplained = no known mistake explains the images; the error is largest on the { $region }
hint-unexplained-advice = compare your colour equation with the contract's term by term, on the scene { $scene }
region-lit-side = lit side
region-unlit-side = unlit side
region-highlight = highlight
region-silhouette = silhouette
region-non-finite = pixels that are NaN or infinite (look for pow of a negative number, 0/0, or normalize of a zero vector)

## A whole class
batch-outside = { $file }: a link to a file outside the class folder; it is not read — hand in the file itself
batch-no-shader = { $file }: a student folder without phong.wgsl, gouraud.wgsl or a single .wgsl file
batch-dangling = { $file }: a link to a file that does not exist; it is not read — hand in the file itself
batch-several-shaders = { $file }: a student folder with { $count } submissions ({ $files }) and none named after its model: name them phong.wgsl and gouraud.wgsl (or .vert/.frag, .html), or keep one

## The terminal's own words
term-graded-as = { $file } as { $model } on { $adapter }
term-hint = hint
term-images = images of the failing scenes: { $dir }
term-images-how = images of the failing scenes: add --artifacts DIR (the images) or --report DIR (a page with them)
term-status = { $status ->
    [passed] PASSED
    [failed] FAILED
    [rejected] REJECTED
   *[other] TOOL ERROR
  }
term-scene-status = { $status ->
    [pass] PASS
    [fail] FAIL
    [timed-out] TIMED OUT
    [not-run] NOT RUN
   *[other] ERROR
  }
term-skipped = SKIPPED

## Hint details (reports)
hint-confidence = { $confidence ->
    [sure] sure
    [likely] likely
   *[other] weak
  }
diagnosis-wrong-model = the { $submitted } model handed in for { $expected }
diagnosis-term = { $term } term × { $factor }
diagnosis-unfinished = unfinished (the ambient term only)
diagnosis-rounding = rounding (ill-conditioned scenes)
diagnosis-unexplained = unexplained

# A course platform's question (PrairieLearn's question.html, written by `shadecheck kit`): what to hand in.
kit-question-ask = Write { $files } for this assignment, keeping the contract's bindings, vertex inputs and entry points (`shadecheck template contract`). Each submission is rendered over the catalog's scenes and compared with the reference; a failing scene says by how much, and the hint names the mistake its images show.
kit-question-ask-glsl = Write { $files } for this assignment in GLSL ES, keeping the starter code's names for the uniforms, attributes and varyings. Each submission is rendered over the catalog's scenes and compared with the reference; a failing scene says by how much, and the hint names the mistake its images show.
# A WebGL page's run, on the terminal.
term-page-errors = { $count ->
    [one] the page's JavaScript error:
   *[other] the page's { $count } JavaScript errors:
  }
term-page-refused = { $count ->
    [one] one request refused (a page may read only its own folder):
   *[other] { $count } requests refused (a page may read only its own folder):
  }
term-page-dialogs = { $count ->
    [one] one dialog or pop-up dismissed:
   *[other] { $count } dialogs or pop-ups dismissed:
  }
