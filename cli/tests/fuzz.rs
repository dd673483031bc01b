//! Fuzzing the model-file, matrix-file and parameter-file paths with proptest: random text
//! and random mutations of the shipped model and matrix files must give `Ok` or a located
//! one-line error, never a panic.

use proptest::prelude::*;

const FILES: [&str; 4] = [
    include_str!("../../examples/models/eight_dof.toml"),
    include_str!("../../examples/models/jeffcott.toml"),
    include_str!("../../examples/models/double_pendulum.toml"),
    include_str!("../../examples/models/eight_dof_newton.toml"),
];

/// Fragments that are likely to hit the parsers' and the engine's edge cases.
const TOKENS: [&str; 32] = [
    "\"",
    "'",
    "\"\"\"",
    "[",
    "]",
    "[[",
    "]]",
    "{",
    "}",
    "=",
    ",",
    ".",
    "\n",
    "#",
    "\\",
    "(",
    ")",
    "*",
    "/",
    "-",
    "^",
    "dot(",
    "ddot(",
    ".powi(",
    "1e308",
    "nan",
    "inf",
    "0",
    "x1",
    "integrate(",
    "sin(",
    "é",
];

#[derive(Debug, Clone)]
enum Mutation {
    Delete { at: usize, len: usize },
    Insert { at: usize, token: usize },
    DuplicateLine { line: usize },
    SwapLines { a: usize, b: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..20).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(at, token)| Mutation::Insert { at, token }),
        any::<usize>().prop_map(|line| Mutation::DuplicateLine { line }),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines { a, b }),
    ]
}

fn boundary(s: &str, at: usize) -> usize {
    let mut at = at % (s.len() + 1);
    while !s.is_char_boundary(at) {
        at -= 1;
    }
    at
}

fn apply(mut s: String, m: &Mutation) -> String {
    match *m {
        Mutation::Delete { at, len } => {
            let a = boundary(&s, at);
            let b = boundary(&s, (a + len).min(s.len()));
            if a < b {
                s.replace_range(a..b, "");
            }
            s
        }
        Mutation::Insert { at, token } => {
            let a = boundary(&s, at);
            s.insert_str(a, TOKENS[token]);
            s
        }
        Mutation::DuplicateLine { line } => {
            let mut lines: Vec<&str> = s.lines().collect();
            if !lines.is_empty() {
                let i = line % lines.len();
                lines.insert(i, lines[i]);
            }
            lines.join("\n")
        }
        Mutation::SwapLines { a, b } => {
            let mut lines: Vec<&str> = s.lines().collect();
            if !lines.is_empty() {
                let n = lines.len();
                lines.swap(a % n, b % n);
            }
            lines.join("\n")
        }
    }
}

fn check(text: &str) {
    match rotorgen::file_model::load_model("fuzz.toml", text) {
        Ok(model) => {
            // A model that loads evaluates without panicking, whatever its values.
            let _ = rotorgen::DynMatrices::matrices_at(&model, 1.0);
            let _ = model.unbalance_forcing(1.0);
            let _ = model.station_positions();
        }
        Err(errors) => {
            for e in &errors.0 {
                let line = e.to_string();
                assert!(line.starts_with("fuzz.toml"), "{line}");
                assert!(!line.contains('\n'), "{line}");
            }
        }
    }
}

const STATION_FILES: [&str; 2] = [
    include_str!("../../examples/rotors/eight_dof.toml"),
    include_str!("../../examples/rotors/sleeved.toml"),
];

fn check_station(text: &str) {
    match rotorgen::rotor::load_station_file("fuzz.toml", text) {
        Ok(rotor) => {
            // A rotor that loads is analysed without panicking, whatever its numbers.
            let spin = rotorgen::DynMatrices::speed_limits(&rotor).map_or(100.0, |(lo, _)| lo);
            let _ = rotorgen::analysis::modal_analysis(&rotor, spin);
            let _ = rotorgen::analysis::unbalance_response(&rotor, &rotor.unbalance(), &[spin]);
            let _ = rotorgen::DynMatrices::matrices_at(&rotor, -1.0);
        }
        Err(errors) => {
            for e in &errors.0 {
                let line = e.to_string();
                assert!(line.starts_with("fuzz.toml"), "{line}");
                assert!(!line.contains('\n'), "{line}");
            }
        }
    }
}

const MATRIX_FILE: &str = include_str!("../../examples/models/eight_dof_matrices.json");

fn check_matrix(text: &str) {
    match rotorgen_cli::model::parse_matrix_file("fuzz.json", text) {
        Ok(model) => {
            // A model that loads is analysed without panicking, whatever its numbers.
            let _ = rotorgen::analysis::modal_analysis(&model, 100.0);
            if let Some(f) = model.unbalance() {
                let _ = rotorgen::analysis::unbalance_response(&model, f, &[10.0, 100.0]);
            }
        }
        Err(e) => {
            let line = e.to_string();
            assert!(line.starts_with("fuzz.json"), "{line}");
            assert!(!line.contains('\n'), "{line}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_model_files_never_panic(
        file in 0..FILES.len(),
        mutations in proptest::collection::vec(mutation(), 1..6),
    ) {
        let text = mutations.iter().fold(FILES[file].to_string(), apply);
        check(&text);
    }

    #[test]
    fn mutated_station_files_never_panic(
        file in 0..STATION_FILES.len(),
        mutations in proptest::collection::vec(mutation(), 1..6),
    ) {
        let text = mutations.iter().fold(STATION_FILES[file].to_string(), apply);
        check_station(&text);
    }

    #[test]
    fn random_station_key_values_never_panic(
        section in prop_oneof![Just("shaft"), Just("disks"), Just("bearings"), Just("materials"), Just("unbalance")],
        key in "[a-z_]{1,8}",
        value in prop_oneof![Just("1.0".to_string()), Just("-1".to_string()), Just("[1, 2]".to_string()), Just("\"steel\"".to_string()), "[ -~]{0,20}"],
    ) {
        let text = format!("{}\n[[{section}]]\n{key} = {value}\n", STATION_FILES[0]);
        check_station(&text);
        check_station(&STATION_FILES[1].replacen("n = 2\n", &format!("n = 2\n{key} = {value}\n"), 1));
    }

    #[test]
    fn mutated_matrix_files_never_panic(mutations in proptest::collection::vec(mutation(), 1..6)) {
        let text = mutations.iter().fold(MATRIX_FILE.to_string(), apply);
        check_matrix(&text);
    }

    #[test]
    fn random_matrix_text_never_panics(text in "[ -~\n]{0,120}") {
        check_matrix(&text);
        check_matrix(&format!("{{\"dof_names\": [\"x\"], \"mass\": [[1]], \"stiffness\": {text}}}"));
    }

    #[test]
    fn random_text_never_panics(text in "[ -~\n\u{e9}]{0,200}") {
        check(&text);
    }

    #[test]
    fn random_key_values_never_panic(
        key in "[a-z_]{1,8}",
        value in prop_oneof![Just("1.0".to_string()), Just("\"x\"".to_string()), "[ -~]{0,20}"],
    ) {
        check(&format!("coordinates = [\"x\"]\n{key} = {value}\n"));
        check(&format!("coordinates = [\"x\"]\nkinetic = \"0.5*m*dot(x).powi(2)\"\n[parameters]\n{key} = {value}\n"));
        let known = vec!["m".to_string(), "b.kxx".to_string()];
        let _ = rotorgen::file_model::read_param_file("p.toml", &format!("{key} = {value}\n[b]\n{key} = {value}\n"), &known);
    }
}
