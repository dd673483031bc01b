#!/usr/bin/env bash
# Build times of a fresh one-model binary crate (the 4-DOF rigid rotor of tests/lean) outside
# the workspace, as a new user builds it: debug profile with its defaults, an own target dir.
# Cold builds with the lean core (`default-features = false`) and with the defaults, one after
# the other in the same run; then the rebuild after editing the model's `potential` attribute
# (median of 3 edits). Usage: scripts/build-times.sh [scratch dir]  (needs the crates cached:
# runs cargo --offline with the workspace's Cargo.lock).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
scratch="${1:-$(mktemp -d)}"
unset CARGO_PROFILE_DEV_DEBUG CARGO_PROFILE_TEST_DEBUG CARGO_TARGET_DIR
model='use rotorgen::{LinearModel, Model};

#[derive(Model)]
#[rotorgen(coordinates = [x, y, theta_x, theta_y], spin = omega)]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2))
    + 0.5 * it * (dot(theta_x).powi(2) + dot(theta_y).powi(2)))]
#[rotorgen(potential = 0.5 * ka * ((x + a * theta_y).powi(2) + (y - a * theta_x).powi(2))
    + 0.5 * kb * ((x - b * theta_y).powi(2) + (y + b * theta_x).powi(2)))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
struct RigidRotor { m: f64, it: f64, ip: f64, ka: f64, kb: f64, a: f64, b: f64 }

fn main() {
    let r = RigidRotor { m: 12.0, it: 0.3, ip: 0.05, ka: 2.0e6, kb: 3.0e6, a: 0.2, b: 0.15 };
    println!("{}", r.stiffness());
}'
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1 || { echo "failed: $*" >&2; return 1; }; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
for variant in lean default; do
  dir="$scratch/$variant"
  mkdir -p "$dir/src"
  features=""
  [ "$variant" = lean ] && features=", default-features = false"
  cat >"$dir/Cargo.toml" <<TOML
[package]
name = "one-model-$variant"
version = "0.1.0"
edition = "2024"

[dependencies]
rotorgen = { path = "$root/runtime"$features }
TOML
  printf '%s\n' "$model" >"$dir/src/main.rs"
  cp "$root/Cargo.lock" "$dir/Cargo.lock"
  (cd "$dir" && cargo fetch --offline >/dev/null 2>&1 || true)
done
for variant in lean default; do
  dir="$scratch/$variant"
  echo "$variant: load $(cut -d' ' -f1-3 /proc/loadavg)"
  cold=$(cd "$dir" && seconds cargo build --offline)
  echo "$variant: cold debug build ${cold}s"
  (cd "$dir" && cargo tree --offline -e normal | grep -cE '^.*(faer|plotters|rayon|toml|serde_json) v' || true) | sed "s/^/$variant: analysis\/plot\/file crates in the tree: /"
done
for variant in lean default; do
  dir="$scratch/$variant"
  times=()
  for k in 0.25 0.75 0.5; do
    sed -i "s/^#\[rotorgen(potential = [0-9.]* \* ka/#[rotorgen(potential = $k * ka/" "$dir/src/main.rs"
    times+=("$(cd "$dir" && seconds cargo build --offline)")
  done
  sorted=$(printf '%s\n' "${times[@]}" | sort -n | tr '\n' ' ')
  echo "$variant: rebuild after editing the model: ${sorted}s (median $(printf '%s\n' "${times[@]}" | sort -n | sed -n 2p)s); load $(cut -d' ' -f1-3 /proc/loadavg)"
done
