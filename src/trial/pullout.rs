//! Pull-out test (MSC/Circ.1053 Appendix 4; ITTC), advisory: IMO sets no limit.
//!
//! From a steady turn with the rudder at δ on the chosen side, the rudder is
//! put amidships. A course-stable ship's yaw rate decays to zero; an unstable
//! one keeps a residual rate in the same direction. The run ends once settled
//! (see [`super::settle`]); the residual is the exact equilibrium at δ = 0 from
//! the settled state (Newton), and a residual |r'| below [`RESIDUAL_ZERO_ND`]
//! counts as zero.

use super::Manoeuvre;
use super::load::LoadCx;
use super::schema::{SideSpec, TrialKindName};
use super::settle::{SETTLED_ACCELERATION_FINE, Settle, steady_state};
use super::{Metrics, Side};
use crate::error::Error;
use crate::physics::ShipModel;
use crate::sim::program::{Action, Program, Trigger};
use crate::sim::track::{End, Track};
use crate::sim::{self, Settings, Start};

/// Hold limit of each phase as a multiple of L/U.
pub const PHASE_LIMIT_L_OVER_U: f64 = 100.0;

/// |r'| below this counts as no residual yaw.
pub const RESIDUAL_ZERO_ND: f64 = 1e-4;

/// Run the pull-out: the steady turn, then rudder amidships. Returns the
/// figures and the track of the pull-out phase (t = 0 at the midships order).
pub fn run(
    model: &ShipModel,
    start: &Start,
    dt_s: f64,
    rudder_rad: f64,
    side: Side,
) -> Result<(Metrics, Track), Error> {
    let l = model.length_m();
    let u0 = start.state.u;
    let l_over_u = l / u0;
    let settings = Settings {
        dt_s,
        time_limit_s: PHASE_LIMIT_L_OVER_U * l_over_u,
        approach_speed_m_s: u0,
        engine: Default::default(),
        // The course-stability trials settle each phase on fixed RK4 steps.
        scheme: Default::default(),
        advance_angle_step_rad: None,
    };
    let phase = |from: &Start, delta: f64| -> Result<Track, Error> {
        let program = Program::new().then(Trigger::AtTime { t_s: 0.0 }, Action::Rudder { angle_rad: delta });
        let mut settle = Settle::with_tolerance(l, l_over_u, SETTLED_ACCELERATION_FINE);
        let min_t = 2.0 * l_over_u;
        let mut stop = |t: &Track| {
            let s = t.last();
            settle.update(s) && s.t >= min_t
        };
        sim::run(model, from, &program, &settings, &mut stop)
    };
    let mut m = Metrics::new();
    let sign = side.sign();
    let turn = phase(start, sign * rudder_rad)?;
    let t_last = turn.last();
    let from = Start {
        state: t_last.state,
        rudder_rad: t_last.rudder_rad,
        propeller_rps: t_last.propeller_rps,
    };
    if turn.end != End::Complete {
        let why = format!(
            "the turn at {:.1}° did not settle within {:.0} s",
            rudder_rad.to_degrees(),
            settings.time_limit_s
        );
        for k in [
            "initial_yaw_rate_deg_s",
            "residual_yaw_rate_deg_s",
            "residual_yaw_rate_nd",
        ] {
            m.undetermined(k, why.clone());
        }
        return Ok((m, turn));
    }
    m.set("initial_yaw_rate_deg_s", sign * t_last.state.r.to_degrees());
    let out = phase(&from, 0.0)?;
    let last = out.last();
    if out.end != End::Complete {
        let why = format!("the pull-out did not settle within {:.0} s", settings.time_limit_s);
        m.undetermined("residual_yaw_rate_deg_s", why.clone());
        m.undetermined("residual_yaw_rate_nd", why);
        return Ok((m, out));
    }
    let s = steady_state(model, last);
    let r_nd = s.r * l / s.speed();
    m.set("residual_yaw_rate_deg_s", sign * s.r.to_degrees());
    m.set("residual_yaw_rate_nd", sign * r_nd);
    m.set("time_to_settle_s", last.t);
    Ok((m, out))
}

/// Run a pull-out (RK4, MMG regime).
pub fn execute(c: &super::context::Context) -> Result<super::context::Outcome, Error> {
    let super::Manoeuvre::PullOut { rudder_rad } = c.spec.manoeuvre else {
        unreachable!("dispatched by kind")
    };
    let (metrics, track) = run(c.model, &c.start, c.dt_s(), rudder_rad, c.spec.side)?;
    Ok(super::context::Outcome::new(
        PHASE_LIMIT_L_OVER_U * c.l_over_u(),
        metrics,
        track,
        false,
    ))
}

/// Load a `kind = "pull-out"` table (as a turning circle's: one held rudder angle).
pub(super) fn load(cx: &mut LoadCx) -> Option<(Manoeuvre, SideSpec)> {
    super::turning::load_like(cx, TrialKindName::PullOut)
}
