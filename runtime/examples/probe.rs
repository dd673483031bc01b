use rotorgen::analysis::*;
fn main() {
    let model = eight_dof_example();
    let speeds = SpeedRange::rpm(0.0, 30000.0, 301).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    for t in &d.tracks {
        let f: Vec<String> = [0, 100, 200, 300].iter().filter_map(|&i| t.points.iter().find(|p| p.speed_index == i)).map(|p| format!("{:.1}Hz/{:?}/δ{:.3}", p.frequency_hz, p.whirl, p.log_dec)).collect();
        println!("track {} n={} {:?}", t.id, t.points.len(), f);
    }
    let c = critical_speeds(&model, &d, &[1.0]).unwrap();
    for c in &c { println!("crit track {} {:.3} rpm {:?} δ {:.3}", c.track, c.speed_rpm, c.whirl, c.log_dec); }
    println!("{:?}", stability_onset(&model, &d).unwrap());
    let m0 = modal_analysis(&model, 0.0).unwrap();
    for m in &m0.modes { println!("{:.2} Hz ζ {:.4} {:?} {:.3}", m.damped_natural_frequency_hz, m.damping_ratio, m.whirl.direction, m.whirl.ratio); }
}
