# robosmc compare: every controller family on Wang 2020's SISO axis.
#
# Common to every controller (the fairness rules of docs/compare.md):
#  - reference x_d = 0.1 (1 - cos 2t) rad, starting at rest on the initial state;
#  - h = 1 ms, dopri5 at 1e-10, 4 s; the same seed, so the same noise sequence for everyone;
#  - sensors: Gaussian noise sigma = 1e-5 rad on x, 1e-3 rad/s on x';
#  - torque disturbance d = 10 sin 10t N m (Wang 2020 Sec. 4.1);
#  - model knowledge: the plant's own model (m = 6.7, c = 2400) everywhere; ffotsmc_spo's
#    M_o = m, C_o = c are the exact model here (one joint: the diagonal is all of it).
# Gain rule (a practitioner's, one bandwidth omega = 10 rad/s for every law):
#  - computed_torque, inner_loop_pd: kp = omega^2, kd = 2 omega (double pole at -omega);
#  - pd: the axis is overdamped (c = 2400 > 2 m omega = 134), so no kd gives a double pole at
#    -omega; kd = 0 and kp = c omega puts the slowest closed-loop pole at -10.3 rad/s (the other
#    at -348); no gravity here;
#  - first_order_smc: Lambda = omega, K = 2 x the disturbance bound (20 N m);
#  - ffotsmc_spo: lambda1 = eta = omega, k1 = 2 omega, k2 = 0.35, k3 = 0.01 (Wang's Sec. 4.1
#    gains, which are this rule); SPO stand-ins of ffotsmc_spo.hpp;
#  - galicki_tsm: Galicki's own gains (lambda0..2, Lambda, kappa, beta: a homogeneous
#    finite-time law, no linear bandwidth to match) with implicit u_r and exact derivatives;
#    its bounds c1..c5 are Galicki's EDDA values (defaults), its disturbance bound alpha0 = 10,
#    alpha1 = 100 (|d| and |d'|);
#  - super_twisting (explicit and implicit): Lambda = omega, L_i = 2 |d'| sum_j |M^-1(q0)|_ij
#    (the bound on |d rho_i/dt| for rho = M^-1 d, x 2 for the motion and the sampling): L =
#    2 x 100 x 0.149; k1 = 2 sqrt(L), k2 = 1.1 L (the default rule);
#  - adaptive_super_twisting (explicit and implicit): Lambda = omega and the defaults
#    (mu = 0.01 rad/s, 10 x the velocity noise; no perturbation bound);
#  - boundary_layer_smc (explicit and implicit): Lambda = omega, K as first_order_smc,
#    phi = h K lambda_max(M^-1(q0)) = 1e-3 x 20.0 x 0.149 (twice the smallest layer the explicit
#    law holds);
#  - adaptive_smc (explicit and implicit relay): Lambda = omega, the defaults (K0 = 1 N m,
#    Kbar = 2000, mu = 0.1 N m) with the band epsilon = 0.05 rad/s (the sampled relay's swing
#    h K lambda_max(M^-1) must stay inside it);
#  - ssosm, issosm: surface slope m = omega, alpha* = 0.9, U_max = 630 rad/s^3 (Ferrara's
#    Table I joint 1), t0 = 0.1 s; issosm's transient ends at tf = 1 s with sdot(t0) = 0 (the
#    differentiator's value is mostly noise, docs/ferrara2015.md).
name: compare_siso_axis
description: >-
  robosmc compare: every controller family on the SISO axis m x'' + c x' = tau + d, one
  reference, one noise sequence, one disturbance, gains at omega = 10 rad/s.
plant:
  type: siso_axis
  mass: 6.7        # kg m^2
  damping: 2400.0  # kg m^2 / s
sample_time: 0.001
duration: 4.0
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
seed: 1
trajectory:
  type: sinusoid
  offset: 0.1
  amplitude: 0.1
  omega: 2.0
  phase: -1.5707963267948966   # 0.1 - 0.1 cos 2t: at rest at 0 at t = 0
sensors:
  position_noise_std: 1.0e-5
  velocity_noise_std: 1.0e-3
torque_disturbances:
  - kind: sinusoid
    amplitude: 10.0
    frequency: 10.0
controllers:
  - {name: pd, type: pd, kp: 24000.0, kd: 0.0}
  - {name: computed_torque, type: computed_torque, kp: 100.0, kd: 20.0}
  - {name: inner_loop_pd, type: inner_loop_pd, kp: 100.0, kd: 20.0}
  - {name: first_order_smc, type: first_order_smc, Lambda: 10.0, K: 20.0}
  - {name: FFOTSMCSPO, type: ffotsmc_spo, preset: FFOTSMCSPO, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400}
  - {name: SMCSPO, type: ffotsmc_spo, preset: SMCSPO, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400}
  - {name: galicki_tsm, type: galicki_tsm, robust_term: implicit, derivatives: exact,
     alpha0_const: 10.0, alpha0_position: 0.0, alpha0_velocity: 0.0,
     alpha1_const: 100.0, alpha1_velocity: 0.0, alpha1_acceleration: 0.0}
  - {name: ssosm, type: ssosm, m: 10.0, alpha_star: 0.9, u_max: 630.0, t0: 0.1}
  - {name: issosm, type: issosm, m: 10.0, alpha_star: 0.9, u_max: 630.0, t0: 0.1, tf: 1.0,
     sdot_start: zero}
  - {name: super_twisting_explicit, type: super_twisting, discretization: explicit,
     Lambda: 10.0, L: 30}
  - {name: super_twisting_implicit, type: super_twisting, discretization: implicit,
     Lambda: 10.0, L: 30}
  - {name: adaptive_super_twisting_explicit, type: adaptive_super_twisting,
     discretization: explicit, Lambda: 10.0}
  - {name: adaptive_super_twisting_implicit, type: adaptive_super_twisting,
     discretization: implicit, Lambda: 10.0}
  - {name: boundary_layer_smc_explicit, type: boundary_layer_smc, discretization: explicit,
     Lambda: 10.0, K: 20.0, phi: 0.003}
  - {name: boundary_layer_smc_implicit, type: boundary_layer_smc, discretization: implicit,
     Lambda: 10.0, K: 20.0, phi: 0.003}
  - {name: adaptive_smc_explicit, type: adaptive_smc, discretization: explicit, Lambda: 10.0,
     epsilon: 0.05}
  - {name: adaptive_smc_implicit, type: adaptive_smc, discretization: implicit, Lambda: 10.0,
     epsilon: 0.05}
