//! Running the `rotorgen` binary from the integration tests.

// Each test file uses the helpers it needs.
#![allow(dead_code)]

use std::process::Command;

/// What one run printed, and its exit status.
pub struct Out {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs the binary in the crate's directory.
pub fn rotorgen(args: &[&str]) -> Out {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorgen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run rotorgen");
    Out {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// A command that must succeed; its standard output.
pub fn ok(args: &[&str]) -> String {
    let o = rotorgen(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
    o.stdout
}

/// A failing command: exit status 1, exactly one `error:` line, no panic or backtrace.
pub fn fails(args: &[&str]) -> String {
    let o = rotorgen(args);
    assert_eq!(o.code, 1, "{args:?} should fail: {}{}", o.stdout, o.stderr);
    let lines: Vec<&str> = o.stderr.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "{args:?}: one line expected, got {:?}",
        o.stderr
    );
    assert!(lines[0].starts_with("error: "), "{}", o.stderr);
    for bad in ["panicked", "backtrace", "internal error"] {
        assert!(!o.stderr.contains(bad), "{}", o.stderr);
    }
    lines[0].to_string()
}
