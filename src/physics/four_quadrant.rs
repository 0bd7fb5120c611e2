//! Four-quadrant open-water propeller thrust and torque: the Wageningen B4-70 (P/D 1.0)
//! Fourier model, valid for any sign of the revolutions and the advance speed
//! (method notes (docs/methods.md) §1a).
//!
//! Coefficients: NTNU-MCS/MarPowSim `thrusterInit.m` (credited there to Smogeli
//! 2006), from the MARIN four-quadrant B-series tests. P/D 1.0 is an inference (it reproduces the Oosterveld & van Oossanen B4-70 polynomial).

use std::f64::consts::PI;

/// A_T,k for k = 0..20.
pub const A_T: [f64; 21] = [
    2.5350e-2, 1.7820e-1, 1.4674e-2, 2.8054e-2, -1.6328e-2, -5.3041e-2, 6.0605e-4, 3.6823e-2, -2.5429e-3, -1.7680e-2,
    2.7331e-3, 2.1436e-2, -2.4782e-3, 1.2317e-3, 5.0980e-3, 7.8076e-3, -3.7816e-3, 3.5353e-3, 5.3014e-3, 2.1940e-3,
    -2.8306e-3,
];

/// B_T,k for k = 0..20.
pub const B_T: [f64; 21] = [
    0.0, -7.4777e-1, -1.3822e-2, 1.0077e-1, -1.1318e-2, 4.7186e-2, 1.0666e-2, -9.0239e-3, -7.8452e-3, 2.3941e-2,
    8.0787e-3, -1.4942e-4, -3.1925e-3, 9.2620e-3, 1.5527e-3, -6.5683e-3, -6.1655e-4, 5.1033e-3, -6.0263e-4, -8.2244e-3,
    -6.3789e-4,
];

/// A_Q,k for k = 0..20 (same source as [`A_T`]).
pub const A_Q: [f64; 21] = [
    2.4645e-3, 2.6718e-2, 1.6056e-3, 6.5822e-3, -2.2497e-3, -7.8062e-3, 2.4126e-4, 6.1475e-3, -1.6065e-3, -3.3291e-3,
    1.2311e-3, 3.1123e-3, -1.2559e-3, 1.3948e-3, 8.8397e-4, 5.0358e-5, -7.9990e-4, 1.3345e-3, 1.1928e-3, -1.3556e-4,
    -7.0825e-4,
];

/// B_Q,k for k = 0..20.
pub const B_Q: [f64; 21] = [
    0.0, -1.1081e-1, 1.5909e-4, 1.6455e-2, -2.0601e-3, 8.5343e-3, 8.7856e-4, -3.1327e-3, -9.6650e-4, 4.3190e-3,
    1.2453e-3, 9.5986e-5, -7.9986e-4, 1.5073e-3, 2.4595e-4, -1.6918e-3, 5.1603e-4, 1.1504e-3, -4.7976e-4, -1.4566e-3,
    2.3280e-4,
];

/// Σ a_k cos kβ + b_k sin kβ from sin β and cos β, by Clenshaw's recurrence (Clenshaw 1955,
/// "A note on the summation of Chebyshev series", MTAC 9) run on the even and the odd harmonics
/// apart. Both cos kβ over even k = 2m and over odd k = 2m + 1 (and the sines alike) obey
/// φ_{m+1} = 2 cos 2β · φ_m − φ_{m−1}, so each of the four sums is one recurrence of ten steps,
/// y_m = c_m + 2 cos 2β · y_{m+1} − y_{m+2}, closed by its own first terms: Σ a_2m cos 2mβ =
/// a_0 + y₁ cos 2β − y₂, Σ b_2m sin 2mβ = y₁ sin 2β, Σ a_2m+1 cos (2m+1)β = (y₀ − y₁) cos β and
/// Σ b_2m+1 sin (2m+1)β = (y₀ + y₁) sin β. Four independent chains of ten multiply-adds, where
/// one recurrence over all twenty harmonics was two chains of twenty: the same sum, half the
/// latency (all agree with the direct sum to round-off: a test).
#[inline]
fn fourier_sc(a: &[f64; 21], b: &[f64; 21], s1: f64, c1: f64) -> f64 {
    let c2 = 2.0 * c1 * c1 - 1.0;
    let s2 = 2.0 * s1 * c1;
    let alpha = 2.0 * c2;
    // Even harmonics k = 2m, m = 10 … 1, and odd ones k = 2m + 1, m = 9 … 0, side by side.
    let (mut ea1, mut ea2, mut eb1, mut eb2) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let (mut oa1, mut oa2, mut ob1, mut ob2) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for m in (1..11).rev() {
        // (c_m − y_{m+2}) is ready a step ahead: one product and one sum on each chain.
        let ea = (a[2 * m] - ea2) + alpha * ea1;
        let eb = (b[2 * m] - eb2) + alpha * eb1;
        let oa = (a[2 * m - 1] - oa2) + alpha * oa1;
        let ob = (b[2 * m - 1] - ob2) + alpha * ob1;
        (ea2, ea1) = (ea1, ea);
        (eb2, eb1) = (eb1, eb);
        (oa2, oa1) = (oa1, oa);
        (ob2, ob1) = (ob1, ob);
    }
    // The odd chains have run m = 10 … 1 on the coefficients of k = 2m − 1, so their y₀ and y₁
    // in the index of the odd series (k = 2m′ + 1, m′ = m − 1) are oa1 and oa2.
    let even = a[0] + ea1 * c2 - ea2 + eb1 * s2;
    let odd = (oa1 - oa2) * c1 + (ob1 + ob2) * s1;
    even + odd
}

/// Σ a_k cos kβ + b_k sin kβ at the angle β.
#[inline]
fn fourier(a: &[f64; 21], b: &[f64; 21], beta: f64) -> f64 {
    let (s1, c1) = beta.sin_cos();
    fourier_sc(a, b, s1, c1)
}

/// sin β and cos β of the advance angle β = atan2(V_A, v_r) without the angle: V_A/R and v_r/R,
/// R = √(V_A² + v_r²) (exact; β = 0 at rest, where every use multiplies by R² = 0).
#[inline]
fn advance_sin_cos(v_a: f64, vr: f64, r2: f64) -> (f64, f64) {
    if r2 > 0.0 {
        let inv = 1.0 / r2.sqrt();
        (v_a * inv, vr * inv)
    } else {
        (0.0, 1.0)
    }
}

/// C_T*(β) = Σ A_T,k cos kβ + B_T,k sin kβ.
pub fn ct_star(beta: f64) -> f64 {
    fourier(&A_T, &B_T, beta)
}

/// C_Q*(β) = Σ A_Q,k cos kβ + B_Q,k sin kβ.
pub fn cq_star(beta: f64) -> f64 {
    fourier(&A_Q, &B_Q, beta)
}

/// Hydrodynamic advance angle β = atan2(V_A, 0.7 π n D) ∈ (−π, π].
#[inline]
pub fn advance_angle(v_a: f64, n: f64, d: f64) -> f64 {
    v_a.atan2(0.7 * PI * n * d)
}

/// Open-water thrust \[N\] at advance speed `v_a` \[m/s\] and revolutions `n` \[1/s\],
/// multiplied by `scale` (see [`scale_to`]).
#[inline]
pub fn thrust(v_a: f64, n: f64, d: f64, rho: f64, scale: f64) -> f64 {
    let vr = 0.7 * PI * n * d;
    let r2 = v_a * v_a + vr * vr;
    let (s1, c1) = advance_sin_cos(v_a, vr, r2);
    scale * fourier_sc(&A_T, &B_T, s1, c1) * 0.5 * rho * r2 * 0.25 * PI * d * d
}

/// Open-water torque \[N·m\] the shaft must supply at advance speed `v_a` \[m/s\] and
/// revolutions `n` \[1/s\]: Q = scale · C_Q*(β) · ½ρ(V_A² + (0.7πnD)²)(π/4)D³. Positive
/// resists ahead rotation; a locked or slowly turning propeller in a flow ahead gives Q < 0
/// (the water drives it ahead, as a turbine).
#[inline]
pub fn torque(v_a: f64, n: f64, d: f64, rho: f64, scale: f64) -> f64 {
    let vr = 0.7 * PI * n * d;
    let r2 = v_a * v_a + vr * vr;
    let (s1, c1) = advance_sin_cos(v_a, vr, r2);
    scale * fourier_sc(&A_Q, &B_Q, s1, c1) * 0.5 * rho * r2 * 0.25 * PI * d * d * d
}

/// The coefficients (k·b_k, −k·a_k) of the slope Σ k(b_k cos kβ − a_k sin kβ) of a series, itself a
/// series of the same form (computed at compile time).
const fn slope_coefficients(a: &[f64; 21], b: &[f64; 21]) -> ([f64; 21], [f64; 21]) {
    let (mut da, mut db) = ([0.0; 21], [0.0; 21]);
    let mut k = 0;
    while k < 21 {
        da[k] = k as f64 * b[k];
        db[k] = -(k as f64) * a[k];
        k += 1;
    }
    (da, db)
}

/// The slope series of C_Q*.
const Q_SLOPE: ([f64; 21], [f64; 21]) = slope_coefficients(&A_Q, &B_Q);

/// [`torque`] and its derivative dQ/dn \[N·m·s\] at fixed inflow: with v_r = 0.7πnD,
/// R² = V_A² + v_r² and β = atan2(V_A, v_r), dβ/dn = −V_A·0.7πD/R², so
/// dQ/dn = K (C_Q*'(β) dβ/dn R² + C_Q* · 2 v_r 0.7πD), K = scale·½ρ(π/4)D³.
#[inline]
pub fn torque_and_slope(v_a: f64, n: f64, d: f64, rho: f64, scale: f64) -> (f64, f64) {
    let w = 0.7 * PI * d;
    let vr = w * n;
    let r2 = v_a * v_a + vr * vr;
    let (s1, c1) = advance_sin_cos(v_a, vr, r2);
    // The value and the slope: two independent recurrences the processor runs side by side.
    let cq = fourier_sc(&A_Q, &B_Q, s1, c1);
    let dcq = fourier_sc(&Q_SLOPE.0, &Q_SLOPE.1, s1, c1);
    let k = scale * 0.5 * rho * 0.25 * PI * d * d * d;
    (k * cq * r2, k * (-dcq * v_a * w + cq * 2.0 * vr * w))
}

/// Σ a_k cos kβ + b_k sin kβ and its first two derivatives at β = ±π/2 (`sign` ±1), where
/// cos kβ and sin kβ are 0 and ±1 (computed at compile time).
const fn at_quarter(a: &[f64; 21], b: &[f64; 21], sign: f64) -> [f64; 3] {
    let mut out = [0.0; 3];
    let mut k = 0;
    while k < 21 {
        // cos(kπ/2) and sin(kπ/2) for k mod 4 = 0, 1, 2, 3; sin kβ flips with β.
        let (c, sn) = match k % 4 {
            0 => (1.0, 0.0),
            1 => (0.0, 1.0),
            2 => (-1.0, 0.0),
            _ => (0.0, -1.0),
        };
        let sn = sn * sign;
        let kf = k as f64;
        out[0] += a[k] * c + b[k] * sn;
        // d/dβ (a cos kβ + b sin kβ) = k(−a sin kβ + b cos kβ); d²/dβ² = −k²(a cos kβ + b sin kβ).
        out[1] += kf * (-a[k] * sn + b[k] * c);
        out[2] += -kf * kf * (a[k] * c + b[k] * sn);
        k += 1;
    }
    out
}

/// C_Q* and its two derivatives at β = +π/2 (a shaft nearly at rest in a flow from ahead).
const CQ_AHEAD_FLOW: [f64; 3] = at_quarter(&A_Q, &B_Q, 1.0);
/// The same at β = −π/2 (a flow from astern).
const CQ_ASTERN_FLOW: [f64; 3] = at_quarter(&A_Q, &B_Q, -1.0);

/// [`torque`] of a shaft turning much slower than the flow, |0.7πnD| ≤ 10⁻⁶|V_A| (the locked
/// shaft's load just off zero, above a few cm/s of inflow), without the series: with
/// v_r = 0.7πnD and β = ±π/2 − v_r/V_A + O((v_r/V_A)³), R²C_Q*(β) = C V_A² − C′V_A v_r +
/// (C + C″/2) v_r² + O(v_r³/V_A), the constants at β = ±π/2. The term left out is of relative
/// order (v_r/V_A)³ ≤ 10⁻¹⁸, so the value is the series' to its round-off (a test); outside that
/// range it is [`torque`] itself.
#[inline]
pub fn slow_torque(v_a: f64, n: f64, d: f64, rho: f64, scale: f64) -> f64 {
    let vr = 0.7 * PI * n * d;
    // (Also the series for a NaN, which the comparison does not admit.)
    if vr.abs() <= 1e-6 * v_a.abs() {
        let [c0, c1, c2] = if v_a > 0.0 { CQ_AHEAD_FLOW } else { CQ_ASTERN_FLOW };
        let r2c = c0 * v_a * v_a - c1 * v_a * vr + (c0 + 0.5 * c2) * vr * vr;
        scale * r2c * 0.5 * rho * 0.25 * PI * d * d * d
    } else {
        torque(v_a, n, d, rho, scale)
    }
}

/// K_Q of the Fourier model at advance ratio J = V_A/(nD) for n > 0.
pub fn kq(j: f64) -> f64 {
    cq_star(j.atan2(0.7 * PI)) * PI / 8.0 * (j * j + 0.49 * PI * PI)
}

/// K_T of the Fourier model at advance ratio J = V_A/(nD) for n > 0:
/// K_T = C_T* (π/8)(J² + 0.49 π²).
pub fn kt(j: f64) -> f64 {
    ct_star(j.atan2(0.7 * PI)) * PI / 8.0 * (j * j + 0.49 * PI * PI)
}

/// The factor that makes the four-quadrant curve give the ship's own first-
/// quadrant K_T at the approach advance ratio J₀, used in every quadrant for the
/// whole run so that the approach stays in equilibrium.
pub fn scale_to(kt_ship_at_j0: f64, j0: f64) -> f64 {
    kt_ship_at_j0 / kt(j0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The slow shaft's torque without the series agrees with the series to the series' own
    /// round-off, ahead and astern, with the flow from ahead and from astern, at the locked-shaft
    /// guard's revolutions and up to the edge of its range; outside that range it is the series.
    /// Near β = ±π/2 Clenshaw's recurrence multiplies by 2 cos 2β ≈ −2, where its rounding errors
    /// add up over a chain's ten terms: 4e-15 relative (about 18 units in the last place) bounds
    /// them; the expansion's own error is of relative order 10⁻¹⁸.
    #[test]
    fn the_slow_torque_is_the_series() {
        let (d, rho, scale) = (9.86, 1025.0, 0.93);
        let (mut fast, mut worst) = (0, 0.0_f64);
        for v_a in [5.3, 0.4, 0.05, -0.7, -4.0] {
            for n in [1.3e-9, -1.3e-9, 2e-7, -2e-7] {
                let vr: f64 = 0.7 * PI * n * d;
                if vr.abs() > 1e-6 * f64::abs(v_a) {
                    continue;
                }
                fast += 1;
                let (q, exact) = (slow_torque(v_a, n, d, rho, scale), torque(v_a, n, d, rho, scale));
                worst = worst.max((q - exact).abs() / exact.abs());
                assert!(
                    (q - exact).abs() <= 4e-15 * exact.abs(),
                    "V_A {v_a}, n {n}: {q} against {exact}"
                );
            }
        }
        assert!(fast >= 12, "{fast}");
        // At the edge of the range the term left out is of relative order 10⁻¹⁸ still.
        let n = 1e-6 * 5.3 / (0.7 * PI * d);
        let (q, exact) = (slow_torque(5.3, n, d, rho, scale), torque(5.3, n, d, rho, scale));
        assert!((q - exact).abs() <= 4e-15 * exact.abs(), "{q} against {exact}");
        println!("largest relative difference {worst:.1e}");
        assert_eq!(slow_torque(5.3, 1.3, d, rho, scale), torque(5.3, 1.3, d, rho, scale));
        assert_eq!(slow_torque(0.0, 1e-9, d, rho, scale), torque(0.0, 1e-9, d, rho, scale));
    }

    #[test]
    fn the_torque_slope_is_the_derivative_of_the_torque() {
        for (v_a, n) in [
            (5.3, 1.4),
            (5.3, -1.2),
            (0.0, 1.0),
            (-2.0, 0.7),
            (4.0, 0.05),
            (3.0, -0.02),
        ] {
            let (q, dq) = torque_and_slope(v_a, n, 9.86, 1025.0, 0.93);
            let q0 = torque(v_a, n, 9.86, 1025.0, 0.93);
            assert!((q - q0).abs() <= 1e-14 * q0.abs().max(1.0), "{q} against {q0}");
            let h = 1e-6;
            let fd = (torque(v_a, n + h, 9.86, 1025.0, 0.93) - torque(v_a, n - h, 9.86, 1025.0, 0.93)) / (2.0 * h);
            assert!(
                (dq - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                "V_A {v_a}, n {n}: {dq} against {fd}"
            );
        }
    }

    // "Test this" values of the docs/methods.md §1a.
    #[test]
    fn reference_values() {
        assert!((ct_star(0.0) - 0.2344).abs() < 5e-4, "{}", ct_star(0.0));
        assert!((kt(0.0) - 0.4451).abs() < 5e-4, "{}", kt(0.0));
        assert!((kt(0.0) / ct_star(0.0) - 1.8991).abs() < 1e-3);
        let c180 = ct_star(PI);
        assert!((c180 - -0.1828).abs() < 5e-4, "{c180}");
        assert!((c180 * 1.8991 - -0.347).abs() < 1e-3);
        assert!((ct_star(PI / 2.0) - -0.770).abs() < 1e-3, "{}", ct_star(PI / 2.0));
        // Zero thrust at β = 25.0°, J = 0.7π tan 25° = 1.03.
        let zero = crate::numeric::bisect_secant(ct_star, 0.3, 0.6, 1e-12).unwrap();
        assert!((zero.to_degrees() - 25.0).abs() < 0.1, "{}", zero.to_degrees());
        assert!((0.7 * PI * zero.tan() - 1.03).abs() < 0.01);
    }

    // Torque: K_Q(0) = 0.0666 from C_Q*(0) = 0.03507 (docs/methods.md §1a), within 1.5 % of
    // the Oosterveld & van Oossanen B4-70 P/D 1.0 polynomial's 0.0675; the locked propeller
    // in a flow ahead is driven as a turbine (C_Q*(90°) < 0), and the torque vanishes at a
    // higher advance ratio than the thrust (a windmilling propeller drags).
    #[test]
    fn torque_reference_values() {
        assert!((cq_star(0.0) - 0.03507).abs() < 5e-5, "{}", cq_star(0.0));
        assert!((kq(0.0) - 0.0666).abs() < 5e-5, "{}", kq(0.0));
        assert!((kq(0.0) - 0.0675).abs() / 0.0675 < 0.015);
        let locked = cq_star(PI / 2.0);
        let direct: f64 = (0..21)
            .map(|k| A_Q[k] * (k as f64 * PI / 2.0).cos() + B_Q[k] * (k as f64 * PI / 2.0).sin())
            .sum();
        assert!((locked - direct).abs() < 1e-14 && locked < -0.1, "{locked}");
        let zero_q = crate::numeric::bisect_secant(cq_star, 0.3, 0.6, 1e-12).unwrap();
        let zero_t = crate::numeric::bisect_secant(ct_star, 0.3, 0.6, 1e-12).unwrap();
        assert!(zero_q > zero_t, "K_Q = 0 at J {:.3}", 0.7 * PI * zero_q.tan());
        assert!((0.7 * PI * zero_q.tan() - 1.10).abs() < 0.01);
        // Q at n > 0 and the K_Q form agree: Q = K_Q ρ n² D⁵.
        let (n, d, rho, j) = (2.0, 5.0, 1025.0, 0.5);
        let q = torque(j * n * d, n, d, rho, 1.0);
        assert!((q - kq(j) * rho * n * n * d.powi(5)).abs() < 1e-9 * q.abs());
    }

    #[test]
    fn series_matches_direct_sum() {
        for b in [-3.0, -1.2, 0.0, 0.4, 2.9] {
            let direct: f64 = (0..21)
                .map(|k| A_T[k] * (k as f64 * b).cos() + B_T[k] * (k as f64 * b).sin())
                .sum();
            assert!((ct_star(b) - direct).abs() < 1e-14);
        }
    }

    // The algebraic sine and cosine and the Clenshaw sums against the angle form term by term,
    // in all four quadrants and at rest.
    #[test]
    fn clenshaw_and_the_algebraic_angle_match_the_direct_sums() {
        let direct = |a: &[f64; 21], b: &[f64; 21], beta: f64| -> (f64, f64) {
            (0..21).fold((0.0, 0.0), |(s, d), k| {
                let (sk, ck) = (k as f64 * beta).sin_cos();
                (s + a[k] * ck + b[k] * sk, d + k as f64 * (b[k] * ck - a[k] * sk))
            })
        };
        for (v_a, n) in [
            (5.3_f64, 1.4_f64),
            (5.3, -1.2),
            (-2.0, 0.7),
            (-3.0, -0.4),
            (0.0, 1.0),
            (4.0, 0.0),
            (1e-3, 2.0),
        ] {
            let (d, rho) = (9.86, 1025.0);
            let vr = 0.7 * PI * n * d;
            let beta = v_a.atan2(vr);
            let k = 0.5 * rho * (v_a * v_a + vr * vr) * 0.25 * PI * d * d;
            let (ct, _) = direct(&A_T, &B_T, beta);
            let (cq, dcq) = direct(&A_Q, &B_Q, beta);
            let t = thrust(v_a, n, d, rho, 1.0);
            assert!(
                (t - ct * k).abs() <= 1e-13 * (ct * k).abs().max(1.0),
                "thrust {t} against {}",
                ct * k
            );
            let q = torque(v_a, n, d, rho, 1.0);
            assert!(
                (q - cq * k * d).abs() <= 1e-13 * (cq * k * d).abs().max(1.0),
                "torque {q}"
            );
            let (s1, c1) = beta.sin_cos();
            let (c, dc) = (
                fourier_sc(&A_Q, &B_Q, s1, c1),
                fourier_sc(&Q_SLOPE.0, &Q_SLOPE.1, s1, c1),
            );
            assert!(
                (c - cq).abs() < 1e-15 && (dc - dcq).abs() < 1e-14,
                "{c} {cq} {dc} {dcq}"
            );
        }
        assert_eq!(thrust(0.0, 0.0, 9.86, 1025.0, 1.0), 0.0);
        assert_eq!(torque_and_slope(0.0, 0.0, 9.86, 1025.0, 1.0), (0.0, 0.0));
    }

    // The split recurrence against the direct sum at 4001 angles around the circle, for the
    // thrust, the torque and the torque's slope series: within a few units of round-off of the
    // sum of the terms' sizes (the slope series' terms reach 20 × 1.5e-3).
    #[test]
    fn the_split_recurrence_matches_the_direct_sum_all_round() {
        let mut worst = 0.0_f64;
        for (a, b) in [(&A_T, &B_T), (&A_Q, &B_Q), (&Q_SLOPE.0, &Q_SLOPE.1)] {
            let size: f64 = (0..21).map(|k| a[k].abs() + b[k].abs()).sum();
            for i in 0..=4000 {
                let beta = -PI + 2.0 * PI * i as f64 / 4000.0;
                let direct: f64 = (0..21)
                    .map(|k| {
                        let (sk, ck) = (k as f64 * beta).sin_cos();
                        a[k] * ck + b[k] * sk
                    })
                    .sum();
                let (s1, c1) = beta.sin_cos();
                let err = (fourier_sc(a, b, s1, c1) - direct).abs() / size;
                worst = worst.max(err);
            }
        }
        assert!(worst < 1e-15, "worst error {worst:e} of the terms' size");
    }

    #[test]
    fn thrust_is_continuous_through_zero_revolutions() {
        let a = thrust(1.0, 1e-9, 0.2, 1025.0, 1.0);
        let b = thrust(1.0, -1e-9, 0.2, 1025.0, 1.0);
        assert!((a - b).abs() < 1e-6, "{a} {b}");
        assert!(a < 0.0, "a locked propeller in a flow drags");
    }
}
