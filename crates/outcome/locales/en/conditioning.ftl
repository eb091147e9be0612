# A failing scene on which f32 arithmetic may legitimately differ from the reference by more than the
# tolerance (reference::conditioning). The scene still fails; the note says why the failure may not be
# the student's.

scene-ill-conditioned = This scene is ill-conditioned for a GPU's 32-bit arithmetic: a correct shader may differ from the reference by about { $estimate } here (the tolerance is { $tolerance }), so this failure may come from rounding rather than from your shader. Ask your instructor before changing code for it.
cause-coverage = vertices { $distance } from the eye round by { $pixels } pixels on screen (the edge margin is { $margin } pixels)
cause-position-rounding = rounding the position of a point { $distance } from the eye changes its colour by about { $error }
cause-position-rounding-light = rounding the position of a point { $distance } from the eye, { $light-distance } from light { $light }, changes its colour by about { $error }
cause-normal-matrix = the normal matrix nearly cancels: K·n amplifies rounding { $amplification } times (colour error about { $error })
cause-shininess = the shininess { $shininess } amplifies the rounding of r·e at the highlight (colour error about { $error })
cause-grazing-light = a light lies in the plane of the surface, so rounding decides whether the highlight is on (colour error about { $error })
cause-unrenderable = the scene cannot be shaded: { $reason }
