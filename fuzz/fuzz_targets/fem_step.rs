//! The FEM time step on small meshes with arbitrary materials, time steps and nodal
//! forces, and a moving spring (the tip contact's kind: in the stiffness blocks and
//! named, so that the preconditioner follows it) that jumps to another element at
//! every step, on one thread per step or two: an error naming its value, or a finite
//! state.
#![no_main]
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use nalgebra::Matrix3;
use nalgebra::Vector3;
use needlesteer_fem::{Embedded, External, Material, MovingSpring, Tissue};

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

/// A spring on one of `tets` (any weights, direction and stiffness), or none.
fn spring(u: &mut Unstructured, tets: &[[usize; 4]]) -> Result<Option<MovingSpring>> {
    if !u.arbitrary::<bool>()? {
        return Ok(None);
    }
    let tet = u.int_in_range(0..=tets.len() - 1)?;
    let mut weights = [0.0; 4];
    for w in &mut weights {
        *w = value(u, 0.25)? * if u.arbitrary()? { -1.0 } else { 1.0 };
    }
    Ok(Some(MovingSpring {
        at: Embedded {
            tet,
            nodes: tets[tet],
            weights,
        },
        direction: Vector3::new(value(u, 1.0)?, value(u, 1.0)?, value(u, 1.0)?),
        stiffness: value(u, 2e4)?,
    }))
}

/// The spring's blocks `k w_a w_b t tᵀ` on its node pairs `a ≥ b`, and its name.
fn external(forces: &[(usize, Vector3<f64>)], spring: Option<MovingSpring>) -> External {
    let mut stiffness = Vec::new();
    if let Some(s) = &spring {
        let block = s.direction * s.direction.transpose() * s.stiffness;
        for (a, wa) in s.at.nodes.iter().zip(&s.at.weights) {
            for (b, wb) in s.at.nodes.iter().zip(&s.at.weights) {
                if a >= b {
                    let m: Matrix3<f64> = block * (wa * wb);
                    stiffness.push((*a, *b, m));
                }
            }
        }
    }
    External {
        forces: forces.to_vec(),
        stiffness,
        damping: Vec::new(),
        moving_spring: spring,
    }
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
    // Two threads per step (from outside the pool: the step moves into it and keeps the
    // other worker awake) for an even number of steps. Derived, not drawn, so the
    // corpus's inputs keep their meaning.
    tissue.set_parallel_step(steps % 2 == 0);
    let tets = tissue.mesh().tets.clone();
    for _ in 0..steps {
        let Ok(s) = spring(&mut u, &tets) else {
            return;
        };
        let finite = forces.iter().all(|(_, v)| v.iter().all(|c| c.is_finite()))
            && s.as_ref().is_none_or(|s| {
                s.stiffness.is_finite()
                    && s.at.weights.iter().all(|w| w.is_finite())
                    && s.direction.iter().all(|c| c.is_finite())
            });
        let ext = external(&forces, s);
        if std::env::var_os("FUZZ_DEBUG").is_some() {
            eprintln!("spring {:?}", ext.moving_spring);
        }
        match tissue.step_coupled(h, &ext) {
            Ok(()) => {
                // Finite inputs give a finite state, or an error, never NaN.
                if finite {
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
