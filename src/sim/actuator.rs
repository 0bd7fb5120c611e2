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
