//! The image, mask and counts do not depend on the thread count.

use crate::common;

use scene::ShadingModel;
use shadecheck_reference::{render, Options, Precision};

#[test]
fn one_two_and_three_threads_give_identical_renders() {
    // 80 rows are five full bands of 16; 37 rows end with a short band.
    for (w, h) in [(96, 80), (70, 37)] {
        let f = common::sphere_frame(w, h, 48, 32);
        for model in ShadingModel::ALL {
            for precision in [Precision::F64, Precision::F32] {
                let base = Options { precision, ..Options::new(model) };
                let one = render(&f, &Options { threads: Some(1), ..base }).unwrap();
                assert!(one.stats.pixels > 500, "{}", one.stats);
                for threads in [Some(2), Some(3), None] {
                    let other = render(&f, &Options { threads, ..base }).unwrap();
                    assert!(other == one, "{w}x{h} {model} {precision:?}: {threads:?} threads differ from 1");
                }
            }
        }
    }
}
