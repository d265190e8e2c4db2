use pushproof::exact::Rational;
use pushproof::tolerance::fixture_frame::{Surd, SurdField};
use pushproof::tolerance::fixture_model::{immobilised, rational_points, FixtureDesign};
use pushproof::tolerance::fixture_radius::certified_radius;
fn main() {
    let p = pushproof::io::parse_part_json(include_str!("parts/fixture_pentagon.json"), "p").unwrap();
    let h = Rational::parse("36364615/1048576").unwrap();
    let d = FixtureDesign { bottom_edge: 1, clamp_edge: 3, height: h.clone() };
    let c = certified_radius(&p, &d).unwrap();
    let (e, m, def) = c.eps_hi.clone().unwrap();
    println!("{} {:?} {:?}", e, def, m);
    let f = SurdField::rationals();
    println!("{:?}", immobilised(&f, &rational_points(&m), &Surd::rational(h)).map(|x| (x.0, x.1.contact, x.1.clamp_edge)));
    println!("{:?}", c.placed.frame.vertices.iter().map(|p| (p.x.as_rational().is_some(), p.y.as_rational().is_some())).collect::<Vec<_>>());
}
