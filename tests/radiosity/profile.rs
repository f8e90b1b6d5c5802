//! A profile of the pair work (ignored: it prints, it does not check).

use super::*;

/// Not a check: prints where the pair work's time goes (kernels, visibility), for
/// profiling. Run with `--ignored --nocapture`.
#[test]
#[ignore = "prints a profile; asserts nothing"]
fn profile_pair_costs() {
    let mut m = box_room(DVec3::new(4.0, 5.0, 3.0), 4.5, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.4, 2.1, 0.72),
        DVec3::new(2.6, 2.9, 0.75),
        4.5,
        0.5,
        "table",
    );
    add_block(
        &mut m,
        DVec3::new(1.8, 1.5, 0.0),
        DVec3::new(2.25, 1.95, 0.45),
        4.5,
        0.5,
        "chair",
    );
    let g = Geometry::new(&m, &[DVec3::new(2.0, 2.5, 2.9)]);
    let n = g.len();
    println!(
        "{n} patches, {} occluders",
        g.occluder.iter().filter(|o| **o).count()
    );
    let t = std::time::Instant::now();
    let mut k = 0u64;
    for i in 0..n {
        for j in i + 1..n {
            if !(g.behind(i, j) || g.behind(j, i)) {
                k += 1;
            }
        }
    }
    println!("behind: {:?} ({k} pairs kept)", t.elapsed());
    let t = std::time::Instant::now();
    let mut s = 0.0;
    for i in 0..n {
        for j in i + 1..n {
            if !(g.behind(i, j) || g.behind(j, i)) {
                s +=
                    candela::radiosity::form_factor::coupling_ref(&g.patch_ref(i), &g.patch_ref(j));
            }
        }
    }
    println!("coupling: {:?} ({s})", t.elapsed());
    let t = std::time::Instant::now();
    let (mut near, mut rays) = (0, 0);
    for i in 0..n {
        for j in i + 1..n {
            if !(g.behind(i, j) || g.behind(j, i)) {
                let (_, r) = g.visibility(i, j);
                rays += r;
                near += u64::from(r > 0);
            }
        }
    }
    println!(
        "visibility: {:?} ({near} pairs near, {rays} rays)",
        t.elapsed()
    );
}
