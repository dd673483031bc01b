//! Repeats one 8-DOF derivation (for profiling with callgrind or perf):
//! `profile_derive [count] [i|euler|small|newton|integral]`.
fn main() {
    use rotorgen_lagrange::seed;
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(1000);
    let spec = match args.next().as_deref() {
        Some("euler") => seed::try_eight_dof_euler_spec(),
        Some("small") => seed::try_eight_dof_small_angle_spec(),
        Some("newton") => seed::try_eight_dof_newton_spec(),
        Some("integral") => seed::try_eight_dof_integral_spec(),
        _ => seed::try_eight_dof_spec(),
    };
    let Ok(spec) = spec else {
        eprintln!("the seed declaration does not parse");
        return;
    };
    let mut ok = 0;
    for _ in 0..n {
        ok += usize::from(rotorgen_lagrange::derive_model(&spec).is_ok());
    }
    println!("{ok} derivations");
}
