//! Actuators that move toward an order at a limited rate (steering gear).

/// A value moving linearly toward its order at `rate` per second.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateLimited {
    /// Present value.
    pub value: f64,
    /// Ordered value.
    pub order: f64,
    /// Rate [unit/s], > 0; `f64::INFINITY` moves at once.
    pub rate: f64,
}

impl RateLimited {
    /// Value after `dt` seconds with the present order.
    #[inline]
    pub fn value_after(&self, dt: f64) -> f64 {
        let gap = self.order - self.value;
        let step = self.rate * dt;
        // A step computed as gap/rate lands on the order despite rounding.
        if gap.abs() <= step * (1.0 + 1e-12) {
            self.order
        } else {
            self.value + step.copysign(gap)
        }
    }

    /// Seconds until the order is reached (0 when it is).
    pub fn time_to_order(&self) -> f64 {
        let gap = (self.order - self.value).abs();
        if gap == 0.0 { 0.0 } else { gap / self.rate }
    }

    /// Advance by `dt` seconds.
    pub fn advance(&mut self, dt: f64) {
        self.value = self.value_after(dt);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moves_at_rate_then_holds() {
        let mut a = RateLimited {
            value: 0.0,
            order: 35.0,
            rate: 2.5,
        };
        assert_eq!(a.time_to_order(), 14.0);
        assert_eq!(a.value_after(4.0), 10.0);
        a.advance(20.0);
        assert_eq!(a.value, 35.0);
        a.order = -5.0;
        assert_eq!(a.value_after(2.0), 30.0);
    }
}

/// The engine: the commanded revolutions move linearly toward the telegraph
/// order at `rate` (the full range in the reversal time); the shaft follows the
/// command through an optional first-order lag `lag_s`. Both are exact in time
/// (no integration error): for a ramp c(t) = c₀ + k t the lagged response is
/// n(t) = c(t) − kT + (n₀ − c₀ + kT) e^{−t/T}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Engine {
    /// Shaft revolutions \[1/s\].
    pub value: f64,
    /// Commanded revolutions (the ramp) \[1/s\].
    pub command: RateLimited,
    /// First-order lag \[s\]; 0 for none.
    pub lag_s: f64,
}

impl Engine {
    /// An engine running steadily at `rps`.
    pub fn steady(rps: f64, rate: f64, lag_s: f64) -> Engine {
        Engine {
            value: rps,
            command: RateLimited {
                value: rps,
                order: rps,
                rate,
            },
            lag_s,
        }
    }

    /// Set the telegraph order.
    pub fn order(&mut self, rps: f64) {
        self.command.order = rps;
    }

    /// Seconds until the command reaches the order (where the ramp has a kink).
    pub fn time_to_order(&self) -> f64 {
        self.command.time_to_order()
    }

    /// Shaft revolutions after `dt` seconds.
    #[inline]
    pub fn value_after(&self, dt: f64) -> f64 {
        if self.lag_s <= 0.0 {
            return self.command.value_after(dt);
        }
        let t_lag = self.lag_s;
        let ramp_end = self.command.time_to_order();
        let c0 = self.command.value;
        let k = if self.command.order >= c0 {
            self.command.rate
        } else {
            -self.command.rate
        };
        let lagged_ramp = |t: f64| c0 + k * t - k * t_lag + (self.value - c0 + k * t_lag) * (-t / t_lag).exp();
        if dt <= ramp_end {
            lagged_ramp(dt)
        } else {
            // After the ramp (or with none): exponential approach to the order.
            let n_end = lagged_ramp(ramp_end);
            let c = self.command.order;
            c + (n_end - c) * (-(dt - ramp_end) / t_lag).exp()
        }
    }

    /// Advance by `dt` seconds.
    pub fn advance(&mut self, dt: f64) {
        self.value = self.value_after(dt);
        self.command.advance(dt);
    }
}

#[cfg(test)]
mod engine_tests {
    use super::*;

    #[test]
    fn ramp_without_lag_reaches_zero_and_full_astern_on_time() {
        // Full ahead 10 → full astern −10 in 120 s: rate 20/120 per s.
        let mut e = Engine::steady(10.0, 20.0 / 120.0, 0.0);
        e.order(-10.0);
        assert!((e.time_to_order() - 120.0).abs() < 1e-12);
        assert!(e.value_after(60.0).abs() < 1e-12);
        assert!((e.value_after(120.0) - -10.0).abs() < 1e-12);
        e.advance(200.0);
        assert_eq!(e.value, -10.0);
    }

    #[test]
    fn lagged_ramp_matches_its_ode() {
        let mut e0 = Engine::steady(10.0, 20.0 / 120.0, 15.0);
        e0.order(-10.0);
        // Integrate dn/dt = (c(t) − n)/T with small Heun steps and compare.
        let c = |t: f64| (10.0 - 20.0 / 120.0 * t).max(-10.0);
        let (mut n, mut t) = (10.0_f64, 0.0_f64);
        let h = 1e-3;
        let mut at90 = None;
        for _ in 0..200_000 {
            let k1 = (c(t) - n) / 15.0;
            let k2 = (c(t + h) - (n + h * k1)) / 15.0;
            n += 0.5 * h * (k1 + k2);
            t += h;
            if at90.is_none() && t >= 90.0 - 1e-9 {
                at90 = Some(n);
            }
        }
        assert!((e0.value_after(90.0) - at90.unwrap()).abs() < 1e-6);
        assert!(
            (e0.value_after(200.0) - n).abs() < 1e-6,
            "{} vs {n}",
            e0.value_after(200.0)
        );
        // Continuity at the end of the ramp.
        let a = e0.value_after(120.0 - 1e-9);
        let b = e0.value_after(120.0 + 1e-9);
        assert!((a - b).abs() < 1e-8);
    }
}
