//! The num-dual route: linear matrices by automatic differentiation of plain-Rust energies.
//!
//! Each model is written once, generically over num-dual number types, as its kinetic energy
//! `T(Ω, t, q, q̇)`, potential energy `V(Ω, q)` and generalized forces `Q(Ω, t, q, q̇)` (the
//! [`Lagrangian`] trait). [`linearize`] then differentiates them exactly (to rounding) at
//! `q = q̇ = 0`:
//!
//! - `M = ∂²T/∂q̇²`
//! - `K = ∂²V/∂q² − ∂²T/∂q² − ∂Q/∂q`
//! - `C(Ω) = N − Nᵀ − ∂Q/∂q̇` with `Nᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ`
//! - `G = dC/dΩ`, `C_b = C(Ω) − Ω G`
//!
//! Why `N − Nᵀ`: the Lagrange operator is `Eᵢ = d/dt(∂T/∂q̇ᵢ) − ∂T/∂qᵢ + ∂V/∂qᵢ − Qᵢ`. To first
//! order, `∂T/∂q̇ᵢ ≈ bᵢ + Σⱼ Mᵢⱼ q̇ⱼ + Σⱼ Nᵢⱼ qⱼ`, whose time derivative contributes
//! `Σⱼ Nᵢⱼ q̇ⱼ` (plus `∂²T/∂q̇ᵢ∂t`, which only feeds the forcing and is zero for the models
//! here); and `∂T/∂qᵢ ≈ aᵢ + Σⱼ (∂²T/∂qᵢ∂q̇ⱼ) q̇ⱼ + Σⱼ (∂²T/∂qᵢ∂qⱼ) qⱼ`, whose q̇ part is
//! `Σⱼ Nⱼᵢ q̇ⱼ`. So the q̇ coefficient of `Eᵢ` is `Nᵢⱼ − Nⱼᵢ − ∂Qᵢ/∂q̇ⱼ`, i.e.
//! `Ω Gᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ − ∂²T/∂q̇ⱼ∂qᵢ` for the part carried by T. For the spinning disk,
//! `T ⊃ ½ IP (Ω − θ̇y sin θx)² ≈ ½ IP Ω² − IP Ω θ̇y θx`, so `N[θy, θx] = −IP Ω`,
//! `N[θx, θy] = 0`, giving `G[θx, θy] = +IP` and `G[θy, θx] = −IP` as in Eq. 2.18.
//!
//! Ω enters as a first-order dual number nested inside the multivariate duals, so G is an exact
//! derivative with respect to the spin speed, not a difference quotient.

use nalgebra::{Const, SMatrix, SVector};
use num_dual::{
    Dual2Vec, Dual64, DualNum, DualVec, HyperDualVec, hessian, jacobian, partial_hessian,
};

use super::eight_dof::{THETA_X, THETA_Y, X1, X2, X3, Y1, Y2, Y3};
use super::params::{
    CXX, CXY, CYX, CYY, DoublePendulumParams, EightDofParams, JeffcottParams, KXX, KXY, KYX, KYY,
};

/// The number types the energies are written over: any real num-dual number (`f64`, `Dual64`,
/// nested vector duals, …) that is `Copy`.
pub trait DualScalar: DualNum<Primitive = f64> + Copy + nalgebra::Scalar {}

impl<D: DualNum<Primitive = f64> + Copy + nalgebra::Scalar> DualScalar for D {}

/// A mechanical model with `N` generalized coordinates, written generically over
/// [`DualScalar`] so that num-dual can differentiate it.
///
/// `omega` is the spin speed Ω (rad/s; ignored by models without spin), `t` the time (s).
pub trait Lagrangian<const N: usize> {
    /// Kinetic energy `T(Ω, t, q, q̇)`.
    fn kinetic_energy<D: DualScalar>(
        &self,
        omega: D,
        t: f64,
        q: &SVector<D, N>,
        qd: &SVector<D, N>,
    ) -> D;

    /// Potential energy `V(Ω, q)`.
    fn potential_energy<D: DualScalar>(&self, omega: D, q: &SVector<D, N>) -> D;

    /// Generalized non-conservative forces `Q(Ω, t, q, q̇)`.
    fn generalized_forces<D: DualScalar>(
        &self,
        omega: D,
        t: f64,
        q: &SVector<D, N>,
        qd: &SVector<D, N>,
    ) -> SVector<D, N>;
}

/// The coefficient matrices of `M q̈ + (C_b + Ω G) q̇ + K q = …`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearMatrices<const N: usize> {
    /// Mass matrix M.
    pub mass: SMatrix<f64, N, N>,
    /// Velocity coefficient not proportional to Ω, C_b.
    pub damping: SMatrix<f64, N, N>,
    /// Velocity coefficient per unit Ω, G.
    pub gyroscopic: SMatrix<f64, N, N>,
    /// Stiffness matrix K.
    pub stiffness: SMatrix<f64, N, N>,
}

impl<const N: usize> LinearMatrices<N> {
    /// `C_b + Ω G`.
    pub fn damping_at(&self, omega: f64) -> SMatrix<f64, N, N> {
        self.damping + self.gyroscopic * omega
    }
}

type Hd<const N: usize> = HyperDualVec<Dual64, Const<N>, Const<N>>;
type D2<const N: usize> = Dual2Vec<Dual64, Const<N>>;
type D1<const N: usize> = DualVec<Dual64, Const<N>>;

fn re<const N: usize>(m: &SMatrix<Dual64, N, N>) -> SMatrix<f64, N, N> {
    m.map(|d| d.re)
}

fn d_omega<const N: usize>(m: &SMatrix<Dual64, N, N>) -> SMatrix<f64, N, N> {
    m.map(|d| d.eps)
}

/// `Nᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ` at `q = q̇ = 0`, spin speed `omega` (seeded: `.eps` is `d/dΩ`).
fn kinetic_mixed<const N: usize, L: Lagrangian<N>>(
    model: &L,
    omega: f64,
    t: f64,
) -> SMatrix<Dual64, N, N> {
    let om = Dual64::new(omega, 1.0);
    let zero = SVector::<Dual64, N>::zeros();
    let (_, _, _, n) = partial_hessian(
        |(qd, q): (SVector<Hd<N>, N>, SVector<Hd<N>, N>)| {
            model.kinetic_energy(Hd::<N>::from_re(om), t, &q, &qd)
        },
        (&zero, &zero),
    );
    n
}

/// Linearize `model` about `q = q̇ = 0` at spin speed `omega` and time `t` (see the module
/// docs for the formulas). For models linear in Ω, `omega = 0` gives `C_b` without rounding.
pub fn linearize<const N: usize, L: Lagrangian<N>>(
    model: &L,
    omega: f64,
    t: f64,
) -> LinearMatrices<N> {
    let om = Dual64::new(omega, 1.0);
    let zero = SVector::<Dual64, N>::zeros();

    let (_, _, m) = hessian(
        |qd: SVector<D2<N>, N>| {
            model.kinetic_energy(D2::<N>::from_re(om), t, &zero.map(D2::<N>::from_re), &qd)
        },
        &zero,
    );
    let (_, _, t_qq) = hessian(
        |q: SVector<D2<N>, N>| {
            model.kinetic_energy(D2::<N>::from_re(om), t, &q, &zero.map(D2::<N>::from_re))
        },
        &zero,
    );
    let (_, v_qq) = {
        let (v, _, h) = hessian(
            |q: SVector<D2<N>, N>| model.potential_energy(D2::<N>::from_re(om), &q),
            &zero,
        );
        (v, h)
    };
    let (_, dq_dq) = jacobian(
        |q: SVector<D1<N>, N>| {
            model.generalized_forces(D1::<N>::from_re(om), t, &q, &zero.map(D1::<N>::from_re))
        },
        &zero,
    );
    let (_, dq_dqd) = jacobian(
        |qd: SVector<D1<N>, N>| {
            model.generalized_forces(D1::<N>::from_re(om), t, &zero.map(D1::<N>::from_re), &qd)
        },
        &zero,
    );
    let n = kinetic_mixed(model, omega, t);

    let c = n - n.transpose() - dq_dqd;
    let gyroscopic = d_omega(&c);
    LinearMatrices {
        mass: re(&m),
        damping: re(&c) - gyroscopic * omega,
        gyroscopic,
        stiffness: re(&(v_qq - t_qq - dq_dq)),
    }
}

/// The gyroscopic matrix carried by the kinetic energy alone, `G = d/dΩ (N − Nᵀ)` with
/// `Nᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ` at `q = q̇ = 0`, spin speed `omega`, time `t`.
pub fn kinetic_gyroscopic<const N: usize, L: Lagrangian<N>>(
    model: &L,
    omega: f64,
    t: f64,
) -> SMatrix<f64, N, N> {
    let n = kinetic_mixed(model, omega, t);
    d_omega(&(n - n.transpose()))
}

/// The raw mixed second derivative `Nᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ` at `q = q̇ = 0`, spin speed `omega`,
/// time `t` (row i: velocity q̇ᵢ, column j: coordinate qⱼ).
pub fn kinetic_mixed_hessian<const N: usize, L: Lagrangian<N>>(
    model: &L,
    omega: f64,
    t: f64,
) -> SMatrix<f64, N, N> {
    re(&kinetic_mixed(model, omega, t))
}

/// Strain energy of one massless half shaft, `(EI/2) ∫₀ᴸ w''(s)² ds`.
///
/// `s` runs from the bearing end (s = 0) to the disk (s = L). The deflection is the cubic
/// without its s² term (zero bending moment at the bearing), `w = a s³ + b s + c`, with
/// `w(0) = w_end`, `w(L) = w_disk`, `dw/ds(L) = slope`. Eliminating b and c:
/// `a = (w_end − w_disk + L·slope) / (2L³)`, and `w'' = 6 a s`. The integral is evaluated by
/// two-point Gauss–Legendre quadrature, exact for the quadratic integrand.
pub fn half_shaft_energy<D: DualScalar>(ei: f64, l: f64, w_end: D, w_disk: D, slope: D) -> D {
    let a = (w_end - w_disk + slope * l) / (2.0 * l.powi(3));
    let g = 1.0 / 3.0f64.sqrt();
    let mut energy = D::zero();
    for s in [0.5 * l * (1.0 - g), 0.5 * l * (1.0 + g)] {
        let curvature = a * (6.0 * s);
        energy += curvature * curvature * (0.5 * l);
    }
    energy * (0.5 * ei)
}

/// Force of a linear 8-coefficient bearing on the journal at displacement (x, y), velocity
/// (ẋ, ẏ): `fx = −kxx x − kxy y − cxx ẋ − cxy ẏ`, `fy = −kyx x − kyy y − cyx ẋ − cyy ẏ`.
pub fn bearing_force<D: DualScalar>(b: &[f64; 8], x: D, y: D, xd: D, yd: D) -> (D, D) {
    let fx = -(x * b[KXX] + y * b[KXY] + xd * b[CXX] + yd * b[CXY]);
    let fy = -(x * b[KYX] + y * b[KYY] + xd * b[CYX] + yd * b[CYY]);
    (fx, fy)
}

/// Plain-Rust energies and forces of the 8-DOF rotor (coordinates `[x1, y1, x2, y2, θx, θy,
/// x3, y3]`), and its matrices by the num-dual route.
pub mod eight_dof {
    use super::*;

    /// Translational kinetic energy `½ [m1(ẋ1² + ẏ1²) + m2(ẋ2² + ẏ2²) + m3(ẋ3² + ẏ3²)]`.
    pub fn translational_kinetic_energy<D: DualScalar>(
        p: &EightDofParams,
        qd: &SVector<D, 8>,
    ) -> D {
        ((qd[X1] * qd[X1] + qd[Y1] * qd[Y1]) * p.m1
            + (qd[X2] * qd[X2] + qd[Y2] * qd[Y2]) * p.m2
            + (qd[X3] * qd[X3] + qd[Y3] * qd[Y3]) * p.m3)
            * 0.5
    }

    /// Approach (i) kinetic energy: translation plus `½ IT (θ̇x² + θ̇y²)` (no spin term).
    pub fn kinetic_energy<D: DualScalar>(p: &EightDofParams, qd: &SVector<D, 8>) -> D {
        translational_kinetic_energy(p, qd)
            + (qd[THETA_X] * qd[THETA_X] + qd[THETA_Y] * qd[THETA_Y]) * (0.5 * p.it)
    }

    /// Approach (ii) kinetic energy: translation plus the disk's full rotational energy
    /// `½ [IT(ωx² + ωy²) + IP ωz²]` with Euler angles θy, then θx, then φ = Ωt:
    /// `ωx = θ̇y sin φ cos θx + θ̇x cos φ`, `ωy = θ̇y cos φ cos θx − θ̇x sin φ`,
    /// `ωz = Ω − θ̇y sin θx`. Not reduced by hand (no sin² φ + cos² φ = 1 applied).
    pub fn spin_kinetic_energy<D: DualScalar>(
        p: &EightDofParams,
        omega: D,
        t: f64,
        q: &SVector<D, 8>,
        qd: &SVector<D, 8>,
    ) -> D {
        let phi = omega * t;
        let (sp, cp) = phi.sin_cos();
        let (sx, cx) = q[THETA_X].sin_cos();
        let (tx, ty) = (qd[THETA_X], qd[THETA_Y]);
        let wx = ty * sp * cx + tx * cp;
        let wy = ty * cp * cx - tx * sp;
        let wz = omega - ty * sx;
        translational_kinetic_energy(p, qd) + ((wx * wx + wy * wy) * p.it + wz * wz * p.ip) * 0.5
    }

    /// Strain energy of the two half shafts, `(EI/2) ∫₀^{2L} (x''² + y''²) dz`, from the cubic
    /// deflection of each half (see [`half_shaft_energy`]). The slope conventions
    /// `dx/dz = +θy`, `dy/dz = −θx` at the disk become, in the bearing-to-disk coordinate s,
    /// slopes `θy`, `−θx` on the left half (s = z) and `−θy`, `+θx` on the right (s = 2L − z).
    pub fn potential_energy<D: DualScalar>(p: &EightDofParams, q: &SVector<D, 8>) -> D {
        let (ei, l) = (p.ei, p.l);
        half_shaft_energy(ei, l, q[X1], q[X2], q[THETA_Y])
            + half_shaft_energy(ei, l, q[Y1], q[Y2], -q[THETA_X])
            + half_shaft_energy(ei, l, q[X3], q[X2], -q[THETA_Y])
            + half_shaft_energy(ei, l, q[Y3], q[Y2], q[THETA_X])
    }

    /// Bearing forces only: bearing 1 on (x1, y1), bearing 2 on (x3, y3).
    pub fn bearing_forces<D: DualScalar>(
        p: &EightDofParams,
        q: &SVector<D, 8>,
        qd: &SVector<D, 8>,
    ) -> SVector<D, 8> {
        let mut f = SVector::<D, 8>::zeros();
        (f[X1], f[Y1]) = bearing_force(&p.bearing1, q[X1], q[Y1], qd[X1], qd[Y1]);
        (f[X3], f[Y3]) = bearing_force(&p.bearing2, q[X3], q[Y3], qd[X3], qd[Y3]);
        f
    }

    /// Approach (i) generalized forces: bearing forces plus the gyroscopic moments on the disk,
    /// `M_gyro,x = −IP Ω θ̇y`, `M_gyro,y = +IP Ω θ̇x`.
    pub fn generalized_forces<D: DualScalar>(
        p: &EightDofParams,
        omega: D,
        q: &SVector<D, 8>,
        qd: &SVector<D, 8>,
    ) -> SVector<D, 8> {
        let mut f = bearing_forces(p, q, qd);
        f[THETA_X] = -(omega * qd[THETA_Y] * p.ip);
        f[THETA_Y] = omega * qd[THETA_X] * p.ip;
        f
    }

    /// Approach (i): gyroscopic moments as generalized forces.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct GyroForceModel(pub EightDofParams);

    impl Lagrangian<8> for GyroForceModel {
        fn kinetic_energy<D: DualScalar>(
            &self,
            _omega: D,
            _t: f64,
            _q: &SVector<D, 8>,
            qd: &SVector<D, 8>,
        ) -> D {
            kinetic_energy(&self.0, qd)
        }
        fn potential_energy<D: DualScalar>(&self, _omega: D, q: &SVector<D, 8>) -> D {
            potential_energy(&self.0, q)
        }
        fn generalized_forces<D: DualScalar>(
            &self,
            omega: D,
            _t: f64,
            q: &SVector<D, 8>,
            qd: &SVector<D, 8>,
        ) -> SVector<D, 8> {
            generalized_forces(&self.0, omega, q, qd)
        }
    }

    /// Approach (ii): the spin carried by the kinetic energy (Euler angles), bearing forces
    /// only as generalized forces.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct SpinEnergyModel(pub EightDofParams);

    impl Lagrangian<8> for SpinEnergyModel {
        fn kinetic_energy<D: DualScalar>(
            &self,
            omega: D,
            t: f64,
            q: &SVector<D, 8>,
            qd: &SVector<D, 8>,
        ) -> D {
            spin_kinetic_energy(&self.0, omega, t, q, qd)
        }
        fn potential_energy<D: DualScalar>(&self, _omega: D, q: &SVector<D, 8>) -> D {
            potential_energy(&self.0, q)
        }
        fn generalized_forces<D: DualScalar>(
            &self,
            _omega: D,
            _t: f64,
            q: &SVector<D, 8>,
            qd: &SVector<D, 8>,
        ) -> SVector<D, 8> {
            bearing_forces(&self.0, q, qd)
        }
    }

    /// Approach (i) matrices (linearized at Ω = 0, t = 0; the model is linear in Ω).
    pub fn matrices(p: &EightDofParams) -> LinearMatrices<8> {
        linearize(&GyroForceModel(*p), 0.0, 0.0)
    }

    /// Approach (i) mass matrix `∂²T/∂q̇²`.
    pub fn mass(p: &EightDofParams) -> SMatrix<f64, 8, 8> {
        matrices(p).mass
    }

    /// Approach (i) bearing damping `C_b = −∂Q/∂q̇` at Ω = 0.
    pub fn damping(p: &EightDofParams) -> SMatrix<f64, 8, 8> {
        matrices(p).damping
    }

    /// Approach (i) gyroscopic matrix `G = −∂²Q/∂q̇∂Ω`.
    pub fn gyroscopic(p: &EightDofParams) -> SMatrix<f64, 8, 8> {
        matrices(p).gyroscopic
    }

    /// Approach (i) stiffness `K = ∂²V/∂q² − ∂Q/∂q`.
    pub fn stiffness(p: &EightDofParams) -> SMatrix<f64, 8, 8> {
        matrices(p).stiffness
    }

    /// Approach (ii) matrices, linearized at spin speed `omega` and time `t`. The spin angle
    /// φ = Ωt is not small; the result should not depend on `t` (nor, being linear in Ω, on
    /// `omega` beyond rounding).
    pub fn spin_energy_matrices(p: &EightDofParams, omega: f64, t: f64) -> LinearMatrices<8> {
        linearize(&SpinEnergyModel(*p), omega, t)
    }

    /// Approach (ii) gyroscopic matrix from the kinetic energy alone, `d/dΩ (N − Nᵀ)` with
    /// `Nᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ`, at spin speed `omega` and time `t`.
    pub fn spin_energy_gyroscopic(p: &EightDofParams, omega: f64, t: f64) -> SMatrix<f64, 8, 8> {
        kinetic_gyroscopic(&SpinEnergyModel(*p), omega, t)
    }
}

/// Plain-Rust energies and forces of the Jeffcott rotor (coordinates `[x, y]`), and its
/// matrices by the num-dual route.
pub mod jeffcott {
    use super::*;

    /// `T = ½ m (ẋ² + ẏ²)`.
    pub fn kinetic_energy<D: DualScalar>(p: &JeffcottParams, qd: &SVector<D, 2>) -> D {
        (qd[0] * qd[0] + qd[1] * qd[1]) * (0.5 * p.m)
    }

    /// `V = ½ k (x² + y²)`.
    pub fn potential_energy<D: DualScalar>(p: &JeffcottParams, q: &SVector<D, 2>) -> D {
        (q[0] * q[0] + q[1] * q[1]) * (0.5 * p.k)
    }

    /// Viscous damping force `Q = −c q̇`.
    pub fn generalized_forces<D: DualScalar>(
        p: &JeffcottParams,
        qd: &SVector<D, 2>,
    ) -> SVector<D, 2> {
        qd.map(|v| -(v * p.c))
    }

    impl Lagrangian<2> for JeffcottParams {
        fn kinetic_energy<D: DualScalar>(
            &self,
            _omega: D,
            _t: f64,
            _q: &SVector<D, 2>,
            qd: &SVector<D, 2>,
        ) -> D {
            kinetic_energy(self, qd)
        }
        fn potential_energy<D: DualScalar>(&self, _omega: D, q: &SVector<D, 2>) -> D {
            potential_energy(self, q)
        }
        fn generalized_forces<D: DualScalar>(
            &self,
            _omega: D,
            _t: f64,
            _q: &SVector<D, 2>,
            qd: &SVector<D, 2>,
        ) -> SVector<D, 2> {
            generalized_forces(self, qd)
        }
    }

    /// All matrices (G is zero).
    pub fn matrices(p: &JeffcottParams) -> LinearMatrices<2> {
        linearize(p, 0.0, 0.0)
    }

    /// Mass matrix `∂²T/∂q̇²`.
    pub fn mass(p: &JeffcottParams) -> SMatrix<f64, 2, 2> {
        matrices(p).mass
    }

    /// Damping matrix `−∂Q/∂q̇`.
    pub fn damping(p: &JeffcottParams) -> SMatrix<f64, 2, 2> {
        matrices(p).damping
    }

    /// Gyroscopic matrix (zero).
    pub fn gyroscopic(p: &JeffcottParams) -> SMatrix<f64, 2, 2> {
        matrices(p).gyroscopic
    }

    /// Stiffness matrix `∂²V/∂q²`.
    pub fn stiffness(p: &JeffcottParams) -> SMatrix<f64, 2, 2> {
        matrices(p).stiffness
    }
}

/// Plain-Rust energies of the planar double pendulum (coordinates `[θ1, θ2]`, absolute angles
/// from the downward vertical), and its matrices by the num-dual route.
pub mod double_pendulum {
    use super::*;

    /// Full nonlinear kinetic energy
    /// `T = ½ (m1 + m2) l1² θ̇1² + ½ m2 l2² θ̇2² + m2 l1 l2 cos(θ1 − θ2) θ̇1 θ̇2`.
    pub fn kinetic_energy<D: DualScalar>(
        p: &DoublePendulumParams,
        q: &SVector<D, 2>,
        qd: &SVector<D, 2>,
    ) -> D {
        let (w1, w2) = (qd[0], qd[1]);
        w1 * w1 * (0.5 * (p.m1 + p.m2) * p.l1 * p.l1)
            + w2 * w2 * (0.5 * p.m2 * p.l2 * p.l2)
            + (q[0] - q[1]).cos() * w1 * w2 * (p.m2 * p.l1 * p.l2)
    }

    /// Potential energy `V = −(m1 + m2) g l1 cos θ1 − m2 g l2 cos θ2`.
    pub fn potential_energy<D: DualScalar>(p: &DoublePendulumParams, q: &SVector<D, 2>) -> D {
        -(q[0].cos() * ((p.m1 + p.m2) * p.g * p.l1) + q[1].cos() * (p.m2 * p.g * p.l2))
    }

    impl Lagrangian<2> for DoublePendulumParams {
        fn kinetic_energy<D: DualScalar>(
            &self,
            _omega: D,
            _t: f64,
            q: &SVector<D, 2>,
            qd: &SVector<D, 2>,
        ) -> D {
            kinetic_energy(self, q, qd)
        }
        fn potential_energy<D: DualScalar>(&self, _omega: D, q: &SVector<D, 2>) -> D {
            potential_energy(self, q)
        }
        fn generalized_forces<D: DualScalar>(
            &self,
            _omega: D,
            _t: f64,
            _q: &SVector<D, 2>,
            _qd: &SVector<D, 2>,
        ) -> SVector<D, 2> {
            SVector::zeros()
        }
    }

    /// All matrices (C_b and G are zero).
    pub fn matrices(p: &DoublePendulumParams) -> LinearMatrices<2> {
        linearize(p, 0.0, 0.0)
    }

    /// Mass matrix `∂²T/∂q̇²` at θ = 0.
    pub fn mass(p: &DoublePendulumParams) -> SMatrix<f64, 2, 2> {
        matrices(p).mass
    }

    /// Stiffness matrix `∂²V/∂q²` at θ = 0.
    pub fn stiffness(p: &DoublePendulumParams) -> SMatrix<f64, 2, 2> {
        matrices(p).stiffness
    }
}
