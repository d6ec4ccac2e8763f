//! The discontinuous projection of adaptive robust control (paper eq. 16).
//!
//! Continuous form, per component `i`:
//!
//! ```text
//! Proj(tau)_i = 0      if theta_i = theta_i,max and tau_i > 0
//!               0      if theta_i = theta_i,min and tau_i < 0
//!               tau_i  otherwise
//! ```
//!
//! In discrete time ([`project_step`]) the estimate is moved by `dt * tau` and clamped
//! back into `[min, max]`, which is the same rule applied to a step that would cross a
//! bound. Either way the estimate never leaves its bounds: the property that lets the
//! robust feedback dominate a bounded parameter error.

use nalgebra::SVector;

use crate::error::{check_finite, Error, Result};

/// The continuous projection of one component of an update `tau` at estimate `theta`.
#[inline]
pub fn proj_rate(theta: f64, tau: f64, min: f64, max: f64) -> f64 {
    if (theta >= max && tau > 0.0) || (theta <= min && tau < 0.0) {
        0.0
    } else {
        tau
    }
}

/// One discrete adaptation step: `theta <- clamp(theta + dt tau, min, max)` per component.
/// A non-finite update leaves the component unchanged, so a NaN never enters an
/// estimate.
#[inline]
pub fn project_step<const N: usize>(
    theta: &mut SVector<f64, N>,
    tau: &SVector<f64, N>,
    dt_s: f64,
    min: &SVector<f64, N>,
    max: &SVector<f64, N>,
) {
    for i in 0..N {
        let next = theta[i] + dt_s * proj_rate(theta[i], tau[i], min[i], max[i]);
        if next.is_finite() {
            theta[i] = next.clamp(min[i], max[i]);
        }
    }
}

/// Checks that bounds are finite, ordered, and contain the initial estimate.
///
/// # Errors
/// Names the first offending component, for example `controller.theta_min.2`.
pub fn check_bounds(field: &str, names: &[&str], initial: &[f64], min: &[f64], max: &[f64]) -> Result<()> {
    for (i, name) in names.iter().enumerate() {
        check_interval(
            [
                &format!("{field}theta_min.{i} ({name})"),
                &format!("{field}theta_max.{i} ({name})"),
                &format!("{field}theta0.{i} ({name})"),
            ],
            min[i],
            max[i],
            initial[i],
        )?;
    }
    Ok(())
}

/// Checks one estimate's interval: `min`, `max` and `initial` finite, `min <= max`, and
/// `initial` in `[min, max]`; `fields` names them in that order.
///
/// # Errors
/// Names the offending value by its field.
pub fn check_interval(fields: [&str; 3], min: f64, max: f64, initial: f64) -> Result<()> {
    let [min_field, max_field, initial_field] = fields;
    let lo = check_finite(min_field, min)?;
    let hi = check_finite(max_field, max)?;
    let x0 = check_finite(initial_field, initial)?;
    if lo > hi {
        return Err(Error::invalid(min_field, format!("lower bound {lo} is above upper bound {hi}")));
    }
    if !(lo..=hi).contains(&x0) {
        return Err(Error::invalid(
            initial_field,
            format!("initial estimate {x0} is outside its bounds [{lo}, {hi}]"),
        ));
    }
    Ok(())
}
