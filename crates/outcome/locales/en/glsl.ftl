# The grader's messages about GLSL ES submissions (WebGL 1 and 2, the WebGL Beginner's Guide's names), in
# English. Every identifier here must exist in every other language's glsl.ftl with the same arguments.

## Reading the files
glsl-html-missing = { $file }: the page has no { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader; put it in a <script type="{ $type }"> element, as the book's examples do
glsl-html-several = { $file }:{ $line }:{ $column }: the page has { $count } { $stage ->
    [vertex] vertex
   *[other] fragment
  } shaders ({ $ids }); hand in a page with one vertex and one fragment shader
glsl-pair-missing = { $file }: the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader { $partner } is missing; a GLSL submission is a pair of files with the same name (phong.vert and phong.frag) or one HTML page

## Validation as a browser does it
glsl-version = { $file }:{ $line }:{ $column }: `#version { $version }` is not a WebGL version; write `#version 300 es` (WebGL 2) or no #version line (WebGL 1, GLSL ES 1.00)
glsl-nul = { $file }:{ $line }:{ $column }: the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader contains a NUL character (byte 0), which GLSL does not allow; save the file again as plain text
glsl-version-mismatch = { $file }: the vertex shader is { $vertex } and the fragment shader { $fragment }; WebGL links only shaders of the same version
glsl-es = { $file }:{ $line }:{ $column }: the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader is not valid { $version }: { $message }
glsl-es-expected-semicolon = { $file }:{ $line }:{ $column }: the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader is not valid { $version }: expected `;` after `{ $after }` (every statement and declaration ends with `;`)
glsl-es-whole = { $file }: the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader is not valid { $version }: { $message }
glsl-es-link = { $file }: the two shaders do not link: { $message }
glsl-es-unavailable = { $file }: the GLSL ES compiler could not start; this is a fault of the grader, tell your instructor
glsl-no-main = { $file }: the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader has no `void main()`

## The interface (the book's names)
glsl-uniform-block = { $file }:{ $line }:{ $column }: `uniform { $name } {"{"} … {"}"}` is a uniform block; the { $profile } interface has only loose uniforms (uniform mat4 uMVMatrix; …)
glsl-unknown-uniform = { $file }:{ $line }:{ $column }: the { $profile } interface has no uniform `{ $name }`, so the grader cannot set it; its uniforms are { $names }
glsl-unknown-uniform-near = { $file }:{ $line }:{ $column }: the { $profile } interface has no uniform `{ $name }` (did you mean `{ $nearest }`?), so the grader cannot set it; its uniforms are { $names }
glsl-unknown-attribute = { $file }:{ $line }:{ $column }: there is no vertex attribute `{ $name }`; the attributes are { $names }
glsl-unknown-attribute-near = { $file }:{ $line }:{ $column }: there is no vertex attribute `{ $name }` (did you mean `{ $nearest }`?); the attributes are { $names }
glsl-uniform-type = { $file }:{ $line }:{ $column }: `{ $name }` ({ $meaning }) is declared { $declared }; the { $profile } interface declares it { $expected }
glsl-attribute-type = { $file }:{ $line }:{ $column }: the attribute `{ $name }` ({ $meaning }) is declared { $declared }; declare it { $expected }
glsl-attribute-in-fragment = { $file }:{ $line }:{ $column }: `attribute { $name }` in the fragment shader: attributes belong to the vertex shader; pass the value on in a varying
glsl-varying-missing = { $file }:{ $line }:{ $column }: the fragment shader reads the varying `{ $name }`, which the vertex shader ({ $vertex }) never declares; declare it there with the same name and type
glsl-varying-type = { $file }:{ $line }:{ $column }: the varying `{ $name }` is { $fragment-type } here and { $vertex-type } in the vertex shader; a varying must have the same type in both

## Translation to the GPU
glsl-translate = { $file }:{ $line }:{ $column }: the grader cannot run this { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader on the GPU: { $message }; rewrite this line more simply (a browser may accept it)
glsl-translate-internal = { $file }: the grader failed to translate the { $stage ->
    [vertex] vertex
   *[other] fragment
  } shader ({ $message }); this is a fault of the grader, tell your instructor

## Notes and skipped scenes
glsl-mediump = { $file }:{ $line }:{ $column }: note: `mediump` is 32-bit here, but on many phones it is 16-bit, and a sharp highlight shows bands; use `precision highp float;` in fragment shaders that light
glsl-language = { $version }, { $profile } interface ({ $most ->
    [1] one
   *[other] up to { $most }
  } { $lights ->
    [directional] directional
    [positional] positional
   *[other] directional or positional
  } { $most ->
    [1] light
   *[other] lights
  }), { $named ->
    [yes] as the instructor names it (--interface or the assignment)
   *[other] recognised from the declarations
  }: { $graded } of { $total } scenes can be drawn through it
glsl-skip-lights = needs { $count } lights; this interface has { $most ->
    [1] one
   *[other] at most { $most }
  }
glsl-skip-positional = needs a positional light; the lights this interface draws (as your shaders declare them) are directional
glsl-skip-directional = needs a directional light; the lights this interface draws (as your shaders declare them) are positional
glsl-skip-unlit = has no light, and your shaders declare no light colour that could turn this interface's one light off
glsl-interface-ambiguous = { $file }: `uniform vec3 { $name };` is the book's positional light, but the book writes it two ways, and the declarations do not say which: in eye space (`vertex.xyz - uLightPosition`) or in object space (`uMVMatrix * vec4(uLightPosition, 1.0)`); the grader does not guess: grade with --interface book-point (eye space) or --interface book-point-object (object space)
glsl-default-material-ambient = { $file }: note: { $name ->
    [none] this interface has no ambient material colour
   *[other] your shaders declare no `{ $name }`
  }: graded with C_a = 1 (the ambient term is I_a alone)
glsl-default-material-diffuse = { $file }: note: { $name ->
    [none] this interface has no diffuse material colour
   *[other] your shaders declare no `{ $name }`
  }: graded with a diffuse material colour of 1
glsl-default-material-specular = { $file }: note: { $name ->
    [none] this interface has no specular material colour
   *[other] your shaders declare no `{ $name }`
  }: graded with a specular material colour of 1
glsl-default-light-ambient = { $file }: note: { $name ->
    [none] this interface has no ambient light
   *[other] your shaders declare no `{ $name }`
  }: graded with no ambient light (I_a = 0)
glsl-default-light-diffuse = { $file }: note: { $name ->
    [none] this interface has no light colour for the diffuse term
   *[other] your shaders declare no `{ $name }`
  }: graded with a white light in the diffuse term
glsl-default-light-specular = { $file }: note: { $name ->
    [none] this interface has no light colour for the specular term
   *[other] your shaders declare no `{ $name }`
  }: graded with a white light in the specular term
glsl-default-attenuation = { $file }: note: this interface has no attenuation: its positional light is graded unattenuated (kc = 1, kl = kq = 0)
glsl-translation-too-large = { $file }: your shader becomes { $bytes } bytes of WGSL, more than the { $limit } the grader checks; make it shorter (a loop instead of copies of the same lines, a function for what repeats)

## What each name of an interface holds (the `meaning` of glsl-uniform-type and glsl-attribute-type)
glsl-meaning-vertex-position = the vertex position, object space
glsl-meaning-vertex-normal = the vertex normal, object space, unit length
glsl-meaning-model-view = M, the modelview matrix: object space to eye space
glsl-meaning-projection-gl = the perspective matrix, OpenGL conventions (z in [-w, w])
glsl-meaning-normal-matrix = K = (M^-1)^T, the normal matrix
glsl-meaning-view = V, the camera's matrix: world space to eye space
glsl-meaning-world = W, the world matrix: object space to world space
glsl-meaning-world-view-projection = P V W, object space to clip space, OpenGL conventions
glsl-meaning-world-inverse-transpose = (W^-1)^T, the world matrix's normal matrix
glsl-meaning-camera-position = the camera's position, { glsl-space }
glsl-meaning-ambient-light = I_a, the scene's ambient light
glsl-meaning-material-ambient = C of the ambient term
glsl-meaning-material-diffuse = C_m of the diffuse term
glsl-meaning-material-specular = C_m of the specular term
glsl-meaning-specular-colour = C_m C_l of the specular term, one colour{ glsl-each }
glsl-meaning-shininess = n, the shininess
glsl-meaning-light-count = the lights in use, 0 to 4
glsl-meaning-light-direction = { $sign ->
    [towards] the direction towards the light
   *[other] the way the light travels
  }, { glsl-space }{ glsl-each }
glsl-meaning-light-position = the light's position, { glsl-space }{ glsl-each }
glsl-meaning-light-homogeneous = { glsl-space }; w = 0: directional (xyz { $sign ->
    [towards] towards the light
   *[other] the way it travels
  }), w = 1: positional{ glsl-each }
glsl-meaning-light-diffuse = C_l of the diffuse term{ glsl-each }
glsl-meaning-light-specular = C_l of the specular term{ glsl-each }
glsl-meaning-light-attenuation = (kc, kl, kq): positional lights are scaled by 1 / (kc + kl d + kq d^2){ glsl-each }
glsl-space = { $space ->
    [object] object space
    [world] world space
   *[other] eye space
  }
glsl-each = { $each ->
    [yes] , per light
   *[other] {""}
  }
