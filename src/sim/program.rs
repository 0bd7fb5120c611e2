//! Programs: sequences of orders, each waiting for its trigger.
//!
//! Every manoeuvre is a program for the same simulator loop. A turning circle is
//! "rudder 35° at t = 0"; a 10°/10° zig-zag is "rudder 10° at t = 0; at Δψ = +10°
//! rudder −10°; at Δψ = −10° rudder +10°; …". Orders fire in sequence: order k is
//! armed only after order k − 1 has fired.

/// When an order is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Trigger {
    /// At a time \[s\] from the start of the program.
    AtTime {
        /// Time from the start \[s\].
        t_s: f64,
    },
    /// When the heading change ψ − ψ0 reaches `change_rad` (signed: a positive
    /// value fires when the heading has changed that much to starboard, a negative
    /// one when it has changed that much to port).
    HeadingChange {
        /// Signed heading change from the initial heading \[rad\].
        change_rad: f64,
    },
    /// When the surge speed through the water u falls to `u_m_s` (from above).
    SurgeBelow {
        /// Surge speed \[m/s\].
        u_m_s: f64,
    },
}

impl Trigger {
    /// For a state trigger: the watched quantity at `state` (heading change from `psi0`, or
    /// surge speed), the level it must reach, and the direction (+1: fires at q ≥ level,
    /// −1: at q ≤ level). `None` for a time trigger.
    pub fn watch(&self, state: &crate::physics::State, psi0: f64) -> Option<(f64, f64, f64)> {
        match *self {
            Trigger::AtTime { .. } => None,
            Trigger::HeadingChange { change_rad } => {
                Some((state.psi - psi0, change_rad, if change_rad >= 0.0 { 1.0 } else { -1.0 }))
            }
            Trigger::SurgeBelow { u_m_s } => Some((state.u, u_m_s, -1.0)),
        }
    }

    /// Whether a state trigger holds at `state`.
    pub fn holds(&self, state: &crate::physics::State, psi0: f64) -> bool {
        self.watch(state, psi0)
            .is_some_and(|(q, level, dir)| dir * (q - level) >= 0.0)
    }

    /// The time derivative of the watched quantity, from the state's derivative.
    pub fn rate(&self, deriv: &crate::physics::State) -> f64 {
        match self {
            Trigger::AtTime { .. } => 1.0,
            Trigger::HeadingChange { .. } => deriv.psi,
            Trigger::SurgeBelow { .. } => deriv.u,
        }
    }
}

/// What an order does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action {
    /// Order the rudder to an angle \[rad\] (positive to starboard); the steering
    /// gear moves it there at its rate.
    Rudder {
        /// Ordered angle \[rad\].
        angle_rad: f64,
    },
    /// Set the propeller revolutions \[1/s\] at once (a controllable test input).
    Propeller {
        /// Revolutions \[1/s\].
        rps: f64,
    },
    /// A telegraph order: the engine ramps to these revolutions \[1/s\] at its
    /// reversal rate, through its lag (every shaft of a twin screw).
    Engine {
        /// Ordered revolutions \[1/s\].
        rps: f64,
    },
    /// Telegraph orders to the two shafts of a twin screw, each ramping at the
    /// reversal rate through the lag.
    Engines {
        /// Starboard shaft \[1/s\].
        starboard_rps: f64,
        /// Port shaft \[1/s\].
        port_rps: f64,
    },
}

/// One order of a program.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Order {
    /// When.
    pub trigger: Trigger,
    /// What.
    pub action: Action,
}

/// A sequence of orders.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Program {
    /// Orders in the sequence they fire.
    pub orders: Vec<Order>,
}

impl Program {
    /// An empty program.
    pub fn new() -> Program {
        Program::default()
    }

    /// Append an order (builder style).
    pub fn then(mut self, trigger: Trigger, action: Action) -> Program {
        self.orders.push(Order { trigger, action });
        self
    }
}
