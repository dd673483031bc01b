//! The large-model analyses of the benches, one at a time, for profiling
//! (`valgrind --tool=callgrind target/release/examples/profile_modal_large campbell`):
//! `lowest` (lowest 12 modes of the 336-DOF beam at one speed), `campbell` (its 61-speed
//! Campbell diagram, default window), `chain N` (the 61-speed Campbell diagram of the 4N-DOF
//! chain), `unbalance` (its 301-speed unbalance sweep), `dense` (one dense modal analysis).
#[path = "../tests/common/mod.rs"]
mod common;

use rotorgen::analysis::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map_or("lowest", |s| s.as_str());
    let repeat: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let beam = common::beam_model(84);
    let t = std::time::Instant::now();
    for _ in 0..repeat {
        match what {
            "lowest" => {
                let opts = ModalOptions {
                    method: EigenMethod::Krylov,
                    window: ModeWindow::lowest(12),
                    ..Default::default()
                };
                let m = modal_analysis_with(&beam, 1000.0, &opts).expect("modal");
                println!("{} modes", m.modes.len());
            }
            "campbell" => {
                let speeds = SpeedRange::rpm(4775.0, 10504.0, 61)
                    .speeds()
                    .expect("speeds");
                let d = campbell(&beam, &speeds).expect("campbell");
                println!("{} tracks", d.tracks.len());
            }
            "chain" => {
                let stations = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(250);
                let chain = common::chain_model(stations);
                let speeds = SpeedRange::rpm(0.0, 30_000.0, 61).speeds().expect("speeds");
                let d = campbell(&chain, &speeds).expect("campbell");
                println!("{} tracks", d.tracks.len());
            }
            "unbalance" => {
                let forcing = Forcing::new(vec![
                    RotatingLoad::unbalance("x42", "y42", 1.0e-4, 0.0),
                    RotatingLoad::unbalance("x1", "y1", 3.0e-5, 120.0),
                ]);
                let sweep = SpeedRange::rpm(0.0, 30_000.0, 301)
                    .speeds()
                    .expect("speeds");
                let r = unbalance_response(&beam, &forcing, &sweep).expect("unbalance");
                println!("{} speeds", r.speeds_rad_s.len());
            }
            _ => {
                let m =
                    modal_analysis_with(&beam, 1000.0, &ModalOptions::all_modes()).expect("modal");
                println!("{} modes", m.modes.len());
            }
        }
    }
    eprintln!("{what} × {repeat}: {:?}", t.elapsed());
}
