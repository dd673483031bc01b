//! The seed models (`rotorgen_models`) from the parameter sets of the independent references.

use rotorgen::Bearing;
use rotorgen_models::{DoublePendulum, EightDof, Jeffcott};

fn bearing(b: &[f64; 8]) -> Bearing {
    let [kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy] = *b;
    Bearing {
        kxx,
        kxy,
        kyx,
        kyy,
        cxx,
        cxy,
        cyx,
        cyy,
    }
}

impl From<&crate::reference::EightDofParams> for EightDof {
    fn from(p: &crate::reference::EightDofParams) -> Self {
        EightDof {
            m1: p.m1,
            m2: p.m2,
            m3: p.m3,
            it: p.it,
            ip: p.ip,
            ei: p.ei,
            l: p.l,
            bearing1: bearing(&p.bearing1),
            bearing2: bearing(&p.bearing2),
        }
    }
}

impl From<&crate::reference::JeffcottParams> for Jeffcott {
    fn from(p: &crate::reference::JeffcottParams) -> Self {
        Jeffcott {
            m: p.m,
            k: p.k,
            c: p.c,
        }
    }
}

impl From<&crate::reference::DoublePendulumParams> for DoublePendulum {
    fn from(p: &crate::reference::DoublePendulumParams) -> Self {
        DoublePendulum {
            m1: p.m1,
            m2: p.m2,
            l1: p.l1,
            l2: p.l2,
            g: p.g,
        }
    }
}
