use nalgebra::Point3;
use needlesteer_control::ProposalSet;
use needlesteer_math::{HelixQuery, SearchStats};
fn main() {
    let set = ProposalSet::new(1.0, 10.0 * std::f64::consts::PI, 100).unwrap();
    let p = Point3::new(0.0, -0.25, 3.938);
    let upper: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    for (i, h) in set.helices().iter().enumerate() {
        let q = HelixQuery::new(h, &p);
        let mut st = SearchStats::default();
        let r = q.closest(0.0, f64::INFINITY, upper, 1e-6, &mut st);
        let iv = q.initial_interval(0.0, f64::INFINITY, upper);
        if st.nodes > 0 && i % 7 == 0 {
            println!(
                "{i} phi {:.2} nodes {} iv {:?} r {:?} a {:.2e}",
                h.twist(),
                st.nodes,
                iv,
                r,
                h.helix_radius()
            );
        }
    }
}
