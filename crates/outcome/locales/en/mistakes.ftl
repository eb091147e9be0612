# The known mistakes: a name (what the mistake is, in the lecture's words) and a hint (what to do).
# Ids must match grade::mistakes::KNOWN; a test fails on a missing or extra one.

## Normals

mistake-normal-by-modelview-name = normal transformed by the modelview instead of K = (M⁻¹)ᵀ
mistake-normal-by-modelview-hint = transform normals with the normal matrix K = (M⁻¹)ᵀ (transforms.normal_matrix): under a non-uniform scale M itself tilts them off the surface

mistake-normal-not-normalized-name = normal not normalized after the normal matrix K (Gouraud)
mistake-normal-not-normalized-hint = K = (M⁻¹)ᵀ does not keep lengths when M scales: normalize K·N before lighting the vertex, n = normalize(K·N)

mistake-phong-not-renormalized-name = normal not renormalized per fragment (Phong)
mistake-phong-not-renormalized-hint = interpolation shortens the normal between vertices: normalize it again in the fragment shader

## The vectors R and E

mistake-reflection-sign-name = reflection vector with the wrong sign (−R instead of R)
mistake-reflection-sign-hint = R is L reflected about N, pointing away from the surface: R = 2(L·N)N − L; WGSL's reflect(l, n) is l − 2(n·l)n = −R, so use reflect(-l, n) or write the formula

mistake-eye-vector-sign-name = eye vector pointing away from the eye
mistake-eye-vector-sign-hint = in eye space the camera sits at the origin, so the vector from the surface point p to the eye is E = normalize(−p)

mistake-blinn-half-vector-name = Blinn's half vector used instead of the reflection vector R
mistake-blinn-half-vector-hint = the lecture's Phong specular term is max(R·E, 0)ⁿ with R = 2(L·N)N − L; (N·H)ⁿ with H = normalize(L + E) is the Blinn-Phong model, whose highlight is wider

## The reflection model: another model's specular term

mistake-specular-in-lambert-name = a specular highlight in a Lambert assignment
mistake-specular-in-lambert-hint = the Lambert model is ambient + diffuse only: colour = C_a·I_a + Σ att·C_d·I_d·max(N·L, 0); a matte surface has no highlight, so remove the specular term (and its pow)
mistake-phong-for-blinn-name = Phong's reflection vector R used instead of Blinn's half vector H
mistake-phong-for-blinn-hint = the assignment is Blinn-Phong: the specular term is max(N·H, 0)ⁿ with H = normalize(L + E), the direction halfway between the light and the eye; max(R·E, 0)ⁿ is Phong's, whose highlight is narrower

## Clamping and guards

mistake-specular-unclamped-name = specular cosine not clamped: pow(r·e, n) without max(r·e, 0)
mistake-specular-unclamped-hint = where R·E < 0 the viewer is outside the highlight: raise max(R·E, 0) to the shininess n (pow of a negative number is undefined and gives NaN)

mistake-diffuse-unclamped-name = Lambert term not clamped: n·l without max(n·l, 0)
mistake-diffuse-unclamped-hint = a surface facing away from the light (N·L < 0) gets no diffuse light: Lambert's term is C_m · C_l · max(N·L, 0), never negative

mistake-specular-unguarded-name = specular not guarded by n·l > 0
mistake-specular-unguarded-hint = a light behind the surface (n·l ≤ 0) gives no highlight: add the specular term only when n·l > 0

## The shininess exponent

mistake-shininess-off-by-one-name = shininess exponent off by one
mistake-shininess-off-by-one-hint = the specular term is max(r·e, 0) raised to exactly the material's shininess n

mistake-shininess-halved-name = shininess exponent halved
mistake-shininess-halved-hint = the Phong specular term is max(R·E, 0)ⁿ with the material's shininess n itself, not n/2: a smaller exponent widens the highlight

## Colours of the terms

mistake-ambient-missing-name = ambient term missing
mistake-ambient-missing-hint = start the colour with the ambient term C_a · I_a (material.ambient * lighting.ambient): without it the unlit side is black

mistake-ambient-uses-diffuse-name = ambient term computed with the diffuse colour
mistake-ambient-uses-diffuse-hint = the ambient term uses the material's ambient colour: C_a · I_a = material.ambient * lighting.ambient, not material.diffuse

mistake-specular-uses-diffuse-name = specular term computed with the diffuse colour
mistake-specular-uses-diffuse-hint = the Phong specular term uses the material's specular colour C_m,s (material.specular) times the light's specular colour, not the diffuse colour

## Attenuation

mistake-attenuation-ignored-name = positional light not attenuated
mistake-attenuation-ignored-hint = scale each positional light's diffuse and specular terms by att = 1/(kc + kl d + kq d²), with d the distance from the surface point to the light

mistake-attenuation-inverse-square-name = attenuation 1/d² instead of 1/(kc + kl d + kq d²)
mistake-attenuation-inverse-square-hint = use the light's own coefficients (kc, kl, kq) = light.attenuation: att = 1/(kc + kl d + kq d²), not the physical 1/d²

mistake-directional-attenuated-name = directional light attenuated
mistake-directional-attenuated-hint = only positional lights (w = 1) are attenuated by 1/(kc + kl d + kq d²); a directional light has att = 1

mistake-attenuation-kl-kq-swapped-name = linear and quadratic attenuation coefficients swapped
mistake-attenuation-kl-kq-swapped-hint = light.attenuation is (kc, kl, kq) in this order: att = 1/(kc + kl d + kq d²), kl multiplies d and kq multiplies d²

## Lights

mistake-light-by-modelview-name = light position transformed again by the modelview
mistake-light-by-modelview-hint = the lights arrive already in eye space: use light.position as it is, without multiplying it by the modelview M

mistake-directional-sign-name = directional light taken as pointing towards the light
mistake-directional-sign-hint = a directional light's vector is the direction its light travels: l = normalize(-position.xyz)

mistake-only-light-zero-name = only the first light used
mistake-only-light-zero-hint = sum the diffuse and specular terms of every light in use: loop j from 0 while j < lighting.count

mistake-ignores-light-count-name = all four light slots lit, ignoring lighting.count
mistake-ignores-light-count-hint = loop only over the lights in use, j < lighting.count; the other slots hold no real light

## Interpolation

mistake-screen-space-interpolation-name = varyings interpolated in screen space (@interpolate(linear))
mistake-screen-space-interpolation-hint = leave the varyings at WGSL's default, perspective-correct interpolation: @interpolate(linear) interpolates in screen space and bends the shading of triangles seen at an angle
