//! The FEM time step on small meshes with arbitrary materials, time steps and nodal
//! forces: an error naming its value, or a finite state.
#![no_main]
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use nalgebra::Vector3;
use needlesteer_fem::{Material, Tissue};

fn value(u: &mut Unstructured, typical: f64) -> Result<f64> {
    Ok(if u.ratio(1, 10)? {
        f64::from_bits(u.arbitrary()?)
    } else {
        typical * 10f64.powf(u.int_in_range(-300..=300)? as f64 / 100.0)
    })
}

fn setup(
    u: &mut Unstructured,
) -> Result<(usize, Material, f64, Vec<(usize, Vector3<f64>)>, usize)> {
    let cells: usize = u.int_in_range(1..=3)?;
    let m = Material {
        youngs_modulus: value(u, 60e3)?,
        poisson_ratio: u.int_in_range(-99..=49)? as f64 / 100.0,
        density: value(u, 1000.0)?,
        mass_damping: value(u, 1.0)?,
        stiffness_damping: value(u, 0.01)?,
    };
    let h = value(u, 0.02)?;
    let nodes = (cells + 1).pow(3);
    let mut forces = Vec::new();
    for _ in 0..u.int_in_range(0..=4)? {
        let node = u.int_in_range(0..=nodes - 1)?;
        forces.push((
            node,
            Vector3::new(value(u, 1.0)?, value(u, 1.0)?, value(u, 1.0)?),
        ));
    }
    Ok((cells, m, h, forces, u.int_in_range(1..=5)?))
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok((cells, material, h, forces, steps)) = setup(&mut u) else {
        return;
    };
    if std::env::var_os("FUZZ_DEBUG").is_some() {
        eprintln!("cells {cells} {material:?} h {h:?} forces {forces:?} steps {steps}");
    }
    let Ok(mut tissue) = Tissue::paper_cube(cells, material) else {
        return;
    };
    let mut f = vec![Vector3::zeros(); tissue.positions().len()];
    for (node, force) in forces {
        f[node] += force;
    }
    for _ in 0..steps {
        match tissue.step(h, &f) {
            Ok(()) => {
                // A finite input force gives a finite state, or an error, never NaN.
                if f.iter().all(|v| v.iter().all(|c| c.is_finite())) {
                    assert!(
                        tissue
                            .positions()
                            .iter()
                            .all(|p| p.iter().all(|c| c.is_finite())),
                        "non-finite positions after an accepted step"
                    );
                }
            }
            Err(e) => {
                assert!(!e.to_string().is_empty());
                break;
            }
        }
    }
});
