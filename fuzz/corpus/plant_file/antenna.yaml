# The satellite-tracking antenna of the control course (thesis
# section 4.3, listings B.3-B.5). Two axes, azimuth psi and elevation theta, each
#   motor (J1, b1, T_c1) -> gear pair with backlash (N = r2/r1 = 30) -> antenna (J2, b2, T_c2)
#   J1 theta_m'' = T_m - tau                  - b1 theta_m' - T_c1 sgn   (eq. 4.1)
#   J2 theta''   = N tau + T_wind (+ T_limit) - b2 theta'   - T_c2 sgn   (eq. 4.2)
# with tau the dead-zone law on theta_m - N theta (play and stiffness at the
# motor shaft). Each shaft sticks at rest while its load is below its Coulomb
# level. The wind (listing B.4) is a seeded random gusting field; the satellite
# (listing B.5) gives the reference angles, and t = 0 is its rise.
# Angles: frame i = east, j = north, k = up; psi from east towards north,
# theta above the horizon (docs/models/antenna.md).
# Sampling: the controller's period is `step` (1 ms here); the solver takes
# `substeps` RK4 steps of 0.1 ms inside it (the thesis's internal step). A
# scenario picks another period with `solver: {step: P}`, which keeps the
# 0.1 ms internal step (docs/scenario-format.md).
name: antenna
description: Satellite-tracking antenna, two geared axes with backlash, wind and a satellite pass
solver:
  method: rk4
  step: 0.001
  substeps: 10
includes:
  - cadmus/model/antenna/dish_wind_load.hpp
  - cadmus/model/antenna/elevation_limit.hpp
  - cadmus/model/antenna/geared_axis.hpp
  - cadmus/model/antenna/satellite_tracker.hpp
  - cadmus/model/antenna/signal_strength.hpp
  - cadmus/model/antenna/wind_field.hpp
states:
  psi_m: {unit: rad, description: azimuth motor angle (N psi when the gear is centred)}
  omega_psi_m: {unit: rad/s, description: azimuth motor speed}
  psi: {unit: rad, description: "antenna azimuth, from east towards north"}
  omega_psi: {unit: rad/s, description: antenna azimuth rate}
  theta_m: {unit: rad, description: elevation motor angle}
  omega_theta_m: {unit: rad/s, description: elevation motor speed}
  theta: {unit: rad, description: antenna elevation above the horizon}
  omega_theta: {unit: rad/s, description: antenna elevation rate}
inputs:
  torque_az: {unit: N m, min: -30, max: 30, description: azimuth motor torque command}
  torque_el: {unit: N m, min: -30, max: 30, description: elevation motor torque command}
parameters:
  backlash: {value: 70e-6, unit: rad, min: 0, max: 0.01, description: total gear play at the motor shaft}
  wind_strength: {value: 30.0, unit: m/s, min: 0, max: 30, description: largest wind speed}
  wind_seed: {value: 1, type: uint64, description: wind sequence (takes effect at reset)}
  axis_mode:
    value: 0
    type: int32
    min: 0
    max: 2
    description: "0 both axes driven; 1 azimuth only (elevation follows the satellite); 2 elevation only"
  pass_time_offset: {value: 0.0, unit: s, min: -600, max: 600, description: satellite time at t = 0 after the rise}
  # The orbit (listing B.5; the course's options): these act at reset, when the
  # satellite's rise is found again; an orbit that never rises is refused then.
  altitude: {value: 200e3, unit: m, min: 100e3, max: 2000e3}
  orbit_period: {value: 1800.0, unit: s, min: 600, max: 7200, description: "sped up for the course (a real 200 km orbit takes 5300 s)"}
  inclination: {value: 0.2617993877991494, unit: rad, min: 0, max: 3.141592653589793, description: 15 degrees}
  node_longitude: {value: 3.151592653589793, unit: rad, min: -6.283185307179586, max: 6.283185307179586, description: "pi + 0.01: the listing's 90 degrees, Earth-fixed"}
constants:
  # Listing B.3's constants.
  az_total_inertia: {value: 0.00017, unit: kg m^2, description: split half to the motor}
  el_total_inertia: {value: 0.00015, unit: kg m^2}
  az_antenna_viscous: {value: 0.0026, unit: N m s/rad, description: b2; b1 = b2 (N-1)/N}
  el_antenna_viscous: {value: 0.003, unit: N m s/rad}
  motor_coulomb: {value: 0.1, unit: N m, description: "T_c1, both axes"}
  az_antenna_coulomb: {value: 36.0, unit: N m}
  el_antenna_coulomb: {value: 18.0, unit: N m}
  torque_limit: {value: 30.0, unit: N m}
  corner_speed: {value: 125.66370614359172, unit: rad/s, description: "1200 rpm; above it the limit falls as w_c/|w|"}
  motor_radius: {value: 0.005, unit: m, description: r1}
  antenna_radius: {value: 0.150, unit: m, description: r2}
  contact_stiffness: {value: 10.0, unit: N m/rad, description: at the motor shaft}
  elevation_stop_stiffness: {value: 2500.0, unit: N m/rad}
  # Orbit (listing B.5) and dish (thesis 4.3.2).
  earth_radius: {value: 6371e3, unit: m}
  sidereal_day: {value: 86164.091, unit: s}
  rise_elevation: {value: -0.017453292519943295, unit: rad, description: -1 degree}
  dish_radius: {value: 0.45, unit: m}
  dish_curvature_radius: {value: 0.75, unit: m}
  pressure_arm: {value: 0.3, unit: m, description: "r_m, pivot to centre of pressure (chosen)"}
  air_density: {value: 1.204, unit: kg/m^3}
models:
  azimuth:
    type: cadmus::model::antenna::GearedAxis
    init: |
      cadmus::model::antenna::AxisTable{
          .total_inertia_kg_m2 = az_total_inertia, .antenna_viscous_nm_s_per_rad = az_antenna_viscous,
          .motor_coulomb_nm = motor_coulomb, .antenna_coulomb_nm = az_antenna_coulomb,
          .torque_limit_nm = torque_limit, .corner_speed_rad_s = corner_speed,
          .motor_radius_m = motor_radius, .antenna_radius_m = antenna_radius,
          .contact_stiffness_nm_per_rad = contact_stiffness},
      substep_s
  elevation:
    type: cadmus::model::antenna::GearedAxis
    init: |
      cadmus::model::antenna::AxisTable{
          .total_inertia_kg_m2 = el_total_inertia, .antenna_viscous_nm_s_per_rad = el_antenna_viscous,
          .motor_coulomb_nm = motor_coulomb, .antenna_coulomb_nm = el_antenna_coulomb,
          .torque_limit_nm = torque_limit, .corner_speed_rad_s = corner_speed,
          .motor_radius_m = motor_radius, .antenna_radius_m = antenna_radius,
          .contact_stiffness_nm_per_rad = contact_stiffness},
      substep_s
  satellite:
    type: cadmus::model::antenna::SatelliteTracker
    init: |
      cadmus::model::antenna::OrbitParameters{
          .earth_radius_m = earth_radius, .altitude_m = altitude, .period_s = orbit_period,
          .inclination_rad = inclination, .node_longitude_rad = node_longitude,
          .sidereal_day_s = sidereal_day, .antenna_latitude_rad = 0.0,
          .antenna_longitude_rad = 0.0, .rise_elevation_rad = rise_elevation}
  dish:
    type: cadmus::model::antenna::DishWindLoad
    init: |
      cadmus::model::antenna::DishGeometry{
          .frontal_radius_m = dish_radius, .curvature_radius_m = dish_curvature_radius,
          .pressure_arm_m = pressure_arm, .air_density_kg_m3 = air_density}
  wind:
    type: cadmus::model::antenna::WindField
    init: wind_strength, wind_seed
  wind_direction:
    type: cadmus::model::antenna::Direction
    init: cadmus::model::antenna::Direction{1.0, 0.0, 0.0}
    description: the wind's direction of travel, held over the step
variables:
  follow_az: {type: uint8, description: "1 while the azimuth follows the satellite (axis_mode 2)"}
  follow_el: {type: uint8, description: "1 while the elevation follows the satellite (axis_mode 1)"}
pre_solve: |
  // The wind moves once per sampling period and is held over it.
  wind.set_strength(wind_strength);
  wind.step(step_s);
  wind_direction = wind.direction();
  follow_az = axis_mode == 2;
  follow_el = axis_mode == 1;
  if (follow_az || follow_el) {
    const auto ref = satellite.look_angles(t + pass_time_offset);
    if (follow_az) {
      psi += cadmus::model::antenna::wrap_angle_rad(ref.azimuth_rad - psi);  // stays continuous
      psi_m = azimuth.ratio() * psi;
      omega_psi = omega_psi_m = 0.0;
    }
    if (follow_el) {
      theta = ref.elevation_rad;
      theta_m = elevation.ratio() * theta;
      omega_theta = omega_theta_m = 0.0;
    }
  }
  // Stiction from the state at the step's start: a shaft at rest under a load
  // below its Coulomb level has its speed set to exactly zero.
  const auto w = dish.torques_nm(psi, theta, wind_direction, wind.speed_m_s());
  azimuth.hold_if_stuck(
      azimuth.loads(azimuth.motor_torque_nm(torque_az, omega_psi_m), psi_m, psi, w.azimuth_nm,
                    backlash),
      omega_psi_m, omega_psi);
  elevation.hold_if_stuck(
      elevation.loads(elevation.motor_torque_nm(torque_el, omega_theta_m), theta_m, theta,
                      w.elevation_nm +
                          cadmus::model::antenna::elevation_limit_torque_nm(
                              theta, elevation_stop_stiffness),
                      backlash),
      omega_theta_m, omega_theta);
algebraic: |
  const auto w = dish.torques_nm(psi, theta, wind_direction, wind.speed_m_s());
  const auto az = azimuth.rates(
      azimuth.loads(azimuth.motor_torque_nm(torque_az, omega_psi_m), psi_m, psi, w.azimuth_nm,
                    backlash),
      omega_psi_m, omega_psi);
  const auto el = elevation.rates(
      elevation.loads(elevation.motor_torque_nm(torque_el, omega_theta_m), theta_m, theta,
                      w.elevation_nm +
                          cadmus::model::antenna::elevation_limit_torque_nm(
                              theta, elevation_stop_stiffness),
                      backlash),
      omega_theta_m, omega_theta);
derivatives:
  psi_m: "follow_az ? 0.0 : az.motor_speed_rad_s"
  omega_psi_m: "follow_az ? 0.0 : az.motor_acceleration_rad_s2"
  psi: "follow_az ? 0.0 : az.antenna_speed_rad_s"
  omega_psi: "follow_az ? 0.0 : az.antenna_acceleration_rad_s2"
  theta_m: "follow_el ? 0.0 : el.motor_speed_rad_s"
  omega_theta_m: "follow_el ? 0.0 : el.motor_acceleration_rad_s2"
  theta: "follow_el ? 0.0 : el.antenna_speed_rad_s"
  omega_theta: "follow_el ? 0.0 : el.antenna_acceleration_rad_s2"
post_solve: |
  // The axis that is not driven sits on the satellite at the step's end too.
  if (follow_az || follow_el) {
    const auto ref = satellite.look_angles(t + pass_time_offset);
    if (follow_az) {
      psi += cadmus::model::antenna::wrap_angle_rad(ref.azimuth_rad - psi);
      psi_m = azimuth.ratio() * psi;
    }
    if (follow_el) {
      theta = ref.elevation_rad;
      theta_m = elevation.ratio() * theta;
    }
  }
outputs:
  psi_ref:
    expr: satellite.look_angles(t + pass_time_offset).azimuth_rad
    unit: rad
    description: satellite azimuth from the navigation computer, in (-pi, pi]
  theta_ref:
    expr: satellite.look_angles(t + pass_time_offset).elevation_rad
    unit: rad
    description: satellite elevation
  satellite_set:
    expr: "t + pass_time_offset >= satellite.set_time_s() ? 1.0 : 0.0"
    description: 1 once the satellite has set (the pass is over)
  pass_length:
    expr: satellite.set_time_s()
    unit: s
    description: the pass's length, rise to set
  signal:
    expr: cadmus::model::antenna::signal_strength_v(psi_ref, theta_ref, psi, theta)
    unit: V
    description: received signal strength U (eq. 4.3)
  error_az:
    expr: cadmus::model::antenna::wrap_angle_rad(psi_ref - psi)
    unit: rad
    description: azimuth tracking error, wrapped to (-pi, pi]
  error_el:
    expr: theta_ref - theta
    unit: rad
    description: elevation tracking error
  wind_yaw:
    expr: wind.yaw_rad()
    unit: rad
    description: the direction the wind travels towards, from east towards north
  wind_pitch: {expr: wind.pitch_rad(), unit: rad}
  wind_speed: {expr: wind.speed_m_s(), unit: m/s}
  wind_torque_az:
    expr: dish.torques_nm(psi, theta, wind.direction(), wind.speed_m_s()).azimuth_nm
    unit: N m
  wind_torque_el:
    expr: dish.torques_nm(psi, theta, wind.direction(), wind.speed_m_s()).elevation_nm
    unit: N m
  motor_torque_az:
    expr: azimuth.motor_torque_nm(torque_az, omega_psi_m)
    unit: N m
    description: torque the azimuth drive delivers (the command within its envelope)
  motor_torque_el:
    expr: elevation.motor_torque_nm(torque_el, omega_theta_m)
    unit: N m
