# A WebGL page's own computations (crates/page): the normal matrix it sets at each draw.
page-normal-matrix-pass = draw { $draw }: the normal matrix is K = (M⁻¹)ᵀ of the model-view matrix
page-normal-matrix-fail = draw { $draw }: the normal matrix is not K = (M⁻¹)ᵀ of the model-view matrix (relative error { $error })
page-normal-matrix-singular = draw { $draw }: the model-view matrix is singular (a zero scale?), so it has no normal matrix
page-normal-matrix-shape = draw { $draw }: the model-view matrix has { $model_view } entries and the normal matrix { $normal }; a mat4 has 16, a mat3 9
page-normal-matrix-modelview = the normal matrix is the model-view matrix M itself: under a non-uniform scale M tilts the normals off the surface; upload K = (M⁻¹)ᵀ (invert, then transpose)
page-normal-matrix-inverse = the normal matrix is M⁻¹, inverted but not transposed: transpose it too, K = (M⁻¹)ᵀ
page-normal-matrix-transpose = the normal matrix is Mᵀ, transposed but not inverted: invert first, K = (M⁻¹)ᵀ
page-normal-matrix-identity = the normal matrix is the identity: it was never set, or set once to I; compute K = (M⁻¹)ᵀ from the model-view matrix before each draw
page-normal-matrix-stale = the normal matrix is K of draw { $draw }'s model-view matrix: compute it again each time the model-view matrix changes
page-normal-matrix-unchanged = the normal matrix is the same as at draw { $draw } though the model-view matrix changed: it was set once and never updated; compute K = (M⁻¹)ᵀ again each time M changes
page-normal-matrix-other = the normal matrix is none of M, M⁻¹, Mᵀ or I: compute K = (M⁻¹)ᵀ from the model-view matrix of the same draw
page-normals-pass = the normals of all { $vertices } vertices are the lecture's: N = N1 + N2 + … of the faces around each vertex, normalized
page-normals-fail = the normals are not the lecture's (at vertex { $vertex }, off by { $error })
page-normals-shape = { $positions } positions but { $normals } normals: the normal buffer needs one normal per vertex
page-normals-not-normalized = the normals point the right way but are not unit length: normalize each sum N = N1 + N2 + … before uploading it
page-normals-inwards = the normals point into the surface: take the cross product as (B − A) × (C − A) for counter-clockwise triangles (or swap the order)
page-normals-one-face = each vertex has the normal of one of its faces: add up the normals of every face around the vertex (N = N1 + N2 + …), then normalize
page-normals-not-merged = the vertices at one position were never merged: each copy kept its own triangle's normal, so the surface looks faceted; sum the faces around each position
page-normals-other = the normals are none of the usual mistakes: compute each face's normal as a cross product of two edges, sum them at each shared vertex and normalize
# A WebGL page run in a browser (crates/grade/src/grader/page.rs): its checks, beside the shaders' scenes.
page-runs-description = The page runs: it draws a first frame with a linked program, without an uncaught JavaScript error
page-normals-description = The normals the page uploads are the lecture's: N = N1 + N2 + … of the faces around each vertex, normalized
page-normal-matrix-description = The normal matrix the page sets at each draw is K = (M⁻¹)ᵀ of its model-view matrix
page-runs-pass = the page drew { $draws } { $draws ->
    [one] time
   *[other] times
  } in { $frames } { $frames ->
    [one] frame
   *[other] frames
  } without an error
page-timed-out = the page did not finish its first frame within { $seconds } s: look for a loop that never ends (at load or in requestAnimationFrame)
page-crashed = the browser's page crashed ({ $why }): the page may allocate too much memory
page-js-error = JavaScript error at { $at }: { $error }{ $count ->
    [one] {""}
   *[other] {" "}({ $count } errors in all)
  }
page-draws-nothing = the page never calls drawArrays or drawElements: nothing was drawn to judge
page-draws-unlinked = draw { $draw } uses a program that did not link (or none): check gl.getProgramParameter(program, gl.LINK_STATUS) and the shaders' info logs
page-no-program = { $file }: no shader program was compiled and linked, and the page has no <script type="x-shader/…"> elements
page-not-captured = not checked: the page never drew a frame to capture
page-no-interface = not checked: the page's attribute and uniform names are none of the interfaces the grader knows; the assignment can name its interface
page-normals-failed = draw { $draw }: { $verdict }. { $hint }
page-normal-matrix-failed = { $verdict }. { $hint }
page-normal-matrix-all-pass = the normal matrix is K = (M⁻¹)ᵀ of the model-view matrix at all { $draws } draws
page-normals-unreadable = draw { $draw }: the normals could not be read ({ $why })
page-normals-not-drawn = not checked: no draw feeds the normal attribute { $name } from a buffer
page-normal-matrix-none = not checked: the page's interface has no normal matrix
page-normal-matrix-not-set = not checked: no draw sets both { $model_view } and { $normal }
page-summary-passed = the shaders pass all { $scenes } scenes and the page its { $checks } checks: { $score } of { $max } points
page-summary-failed = the shaders pass, but { $count ->
    [one] one check of the page fails
   *[other] { $count } checks of the page fail
  }: { $score } of { $max } points
page-normals-function-description = The page's own normals function, run on the catalog's meshes (a sphere, a torus, a cube), returns the lecture's normals
page-function-pass = { $name } returns the lecture's normals for all { $meshes } of the catalog's meshes
page-function-fail = { $name } on the catalog's { $mesh }: { $why }
page-function-missing = { $name } is not a function in the page ({ $what }): the assignment asks for it by this name
page-function-failed-to-run = { $name } did not return: { $why }
page-function-unreadable = the answers of { $name } could not be read ({ $why })
page-canvas-description = The page as drawn: its canvas after the first frame is the reference's rendering of the same draws (its buffers and uniforms), as an 8-bit canvas shows it
page-canvas-pass = the canvas is the reference's rendering of the page's own draws: at most { $error } codes apart (tolerance { $tolerance }) over { $compared } pixels
page-canvas-fail = the canvas is not what the page's own draws should show: { $count } pixels differ by more than { $tolerance } codes, at most { $error } (at { $x }, { $y }); the buffers and uniforms are the page's, so look at the shaders and the GL state (viewport, depth test)
page-canvas-unreadable = not checked: draw { $draw } cannot be rendered by the reference ({ $why })
page-canvas-k-translation = not checked: the normal matrix the page sets carries a translation (its fourth column), which a shader's K · vec4(N, 1.0) adds to every normal; the normal-matrix check says what K should be
page-normals-other-reading = the normals are the other reading of N = N1 + N2 + …: this assignment asks for the sum of the faces' unit normals (the slides) or of the raw cross products (the textbook's helper); see the assignment and sum as it says, then normalize
# A page's mistakes by name, for the class page's "what the class got wrong".
page-mistake-normals-not-normalized-name = the page's normals never normalized
page-mistake-normals-inwards-name = the page's normals pointing into the surface
page-mistake-normals-one-face-per-vertex-name = one face's normal per vertex, never summed
page-mistake-normals-not-merged-name = vertices at one position never merged (a faceted surface)
page-mistake-normals-other-reading-name = the other reading of N = N1 + N2 + … than the assignment's
page-mistake-normal-matrix-model-view-name = the model-view matrix M uploaded as the normal matrix
page-mistake-normal-matrix-inverse-not-transposed-name = M⁻¹ without the transpose as the normal matrix
page-mistake-normal-matrix-transpose-only-name = Mᵀ without the inverse as the normal matrix
page-mistake-normal-matrix-identity-name = the identity as the normal matrix
page-mistake-normal-matrix-stale-name = an earlier draw's normal matrix, never updated
page-mistake-normal-matrix-unchanged-name = a normal matrix set once and never updated
