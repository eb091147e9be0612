//! The reflection model as a dimension of the render: Lambert is the Phong equation without its
//! highlight (bit for bit the render of the same frame with a black specular material), Blinn–Phong
//! changes the highlight only, over the whole built-in catalog and both shading methods.

use scene::{builtin_catalog, ReflectionModel, ShadingModel};
use shadecheck_reference::{render, Options, Render};

fn differing_pixels(a: &Render, b: &Render) -> usize {
    a.image.pixels.iter().zip(&b.image.pixels).filter(|(p, q)| p != q).count()
}

#[test]
fn lambert_is_phong_without_the_highlight_and_blinn_changes_only_the_highlight() {
    let mut highlighted = 0;
    for (path, scene) in builtin_catalog().unwrap() {
        let frame = scene.frame().unwrap();
        let mut matte = frame.clone();
        matte.uniforms.material.specular = [0.0; 3];
        let has_highlight = frame.specialisation().specular;
        for model in ShadingModel::ALL {
            let at = |reflection| render(&frame, &Options { reflection, ..Options::new(model) }).unwrap();
            let phong = at(ReflectionModel::Phong);
            let lambert = at(ReflectionModel::Lambert);
            let blinn = at(ReflectionModel::BlinnPhong);
            let phong_matte = render(&matte, &Options::new(model)).unwrap();
            let name = format!("{} {model}", path.display());
            assert_eq!(lambert.image, phong_matte.image, "{name}: Lambert = Phong with C_s = 0");
            assert_eq!(lambert.mask, phong.mask, "{name}: the reflection model moves no edge");
            assert_eq!(blinn.mask, phong.mask, "{name}");
            if has_highlight {
                // A specular colour does not make a highlight show (behind-light-grazing-view's is
                // guarded away): count the scenes where it does.
                let (blinn_phong, lambert_phong) =
                    (differing_pixels(&blinn, &phong), differing_pixels(&lambert, &phong));
                println!("{name}: Blinn differs from Phong at {blinn_phong} pixels, Lambert at {lambert_phong}");
                highlighted += usize::from(lambert_phong > 0 && blinn_phong > 0);
            } else {
                assert_eq!(blinn.image, phong.image, "{name}: no highlight, nothing for Blinn to change");
                assert_eq!(lambert.image, phong.image, "{name}");
            }
        }
    }
    assert!(highlighted >= 10, "the catalog has highlights to tell the models apart: {highlighted}");
}

/// Lambert's equation has no highlight, so what makes a scene ill-conditioned through its highlight
/// (a high shininess amplifying r·e's rounding) does not in a Lambert assignment; Lambert's estimate is
/// never above Phong's, and equals it where the scene has no highlight to amplify.
#[test]
fn a_scene_ill_conditioned_by_its_highlight_is_not_in_the_lambert_model() {
    use shadecheck_reference::{conditioning, conditioning_in, Cause};
    let tolerance = 1e-4;
    let mut relieved = Vec::new();
    for (path, scene) in builtin_catalog().unwrap() {
        let frame = scene.frame().unwrap();
        let phong = conditioning(&frame, tolerance);
        let lambert = conditioning_in(&frame, tolerance, ReflectionModel::Lambert);
        let name = path.display().to_string();
        assert!(lambert.estimated_colour_error <= phong.estimated_colour_error, "{name}");
        assert!(lambert.causes.iter().all(|c| !matches!(c, Cause::Shininess { .. })), "{name}: {:?}", lambert.causes);
        if phong.ill_conditioned && !lambert.ill_conditioned {
            relieved.push(name);
        }
    }
    // The book's Lambert examples graded with their undeclared specular colours set white (the rule
    // for what an interface leaves out): high-shininess is then ill-conditioned by its highlight alone.
    let (_, shiny) = builtin_catalog().unwrap().into_iter().find(|(p, _)| p.ends_with("high-shininess.toml")).unwrap();
    let mut frame = shiny.frame().unwrap();
    frame.uniforms.material.specular = [1.0; 3];
    frame.uniforms.lighting.lights.iter_mut().for_each(|l| l.specular = [1.0; 3]);
    let phong = conditioning(&frame, tolerance);
    assert!(phong.ill_conditioned && phong.causes.iter().any(|c| matches!(c, Cause::Shininess { .. })), "{phong:?}");
    let lambert = conditioning_in(&frame, tolerance, ReflectionModel::Lambert);
    assert!(!lambert.ill_conditioned, "{lambert:?}");
    println!("relieved in the catalog as written: {relieved:?}");
}
