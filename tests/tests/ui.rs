//! Compile-fail tests of `#[derive(Model)]`: each bad declaration in `ui/` and the errors it
//! must give, in `ui/*.stderr`. Regenerate with `TRYBUILD=overwrite cargo test --test ui`.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
