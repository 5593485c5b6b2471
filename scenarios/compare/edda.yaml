# robosmc compare: every controller family on Galicki 2015's EDDA (stand-in theta).
#
# Common to every controller (the fairness rules of docs/compare.md):
#  - reference q_d = offset + A sin(2t - pi/2) = q0 + A (1 - cos 2t), starting at rest on q0;
#  - h = 1 ms, 4 s; the same seed, so the same noise sequence for everyone;
#  - sensors: Gaussian noise sigma = 1e-5 rad on q, 1e-3 rad/s on q';
#  - torque disturbance 2 sin 5t N m on every joint;
#  - model knowledge: pd (gravity), computed_torque, first_order_smc, galicki_tsm, inner_loop_pd,
#    ssosm, issosm, super_twisting, adaptive_super_twisting (inner loop: viscous friction in,
#    Coulomb out), boundary_layer_smc and adaptive_smc (no friction, as first_order_smc) use the
#    plant's own model (the default nominal model); ffotsmc_spo knows only a diagonal part: M_o =
#    diag M(q0) = [1.80572, 0.3658] kg m^2 and C_o = 0 (EDDA has no friction) (read off the plant,
#    not identified).
# Gain rule (a practitioner's, one bandwidth omega = 10 rad/s for every law):
#  - computed_torque, inner_loop_pd: kp = omega^2, kd = 2 omega (double pole at -omega);
#  - pd (+ gravity compensation): kp = M_ii(q0) omega^2, kd = 2 M_ii(q0) omega - c_i, the
#    double pole at -omega of each decoupled joint M_ii s^2 + (c_i + kd) s + kp;
#  - first_order_smc: Lambda = omega, K = 2 x the disturbance bound (4 N m);
#  - ffotsmc_spo: lambda1 = eta = omega, k1 = 2 omega, k2 = 0.35, k3 = 0.01 (Wang's Sec. 4.1
#    gains, which are this rule); SPO stand-ins of ffotsmc_spo.hpp;
#  - galicki_tsm: Galicki's own gains (lambda0..2, Lambda, kappa, beta: a homogeneous
#    finite-time law, no linear bandwidth to match) with implicit u_r and exact derivatives;
#    its bounds c1..c5 are Galicki's EDDA values (defaults), its disturbance bound
#    alpha0 = 2, alpha1 = 10 (|d| and |d'|);
#  - super_twisting (explicit and implicit): Lambda = omega, L_i = 2 |d'| sum_j |M^-1(q0)|_ij
#    (the bound on |d rho_i/dt| for rho = M^-1 d, x 2 for the motion and the sampling): L =
#    2 x 10 x (7.41, 17.25); k1 = 2 sqrt(L), k2 = 1.1 L (the default rule);
#  - adaptive_super_twisting (explicit and implicit): Lambda = omega and the defaults
#    (mu = 0.01 rad/s, 10 x the velocity noise; no perturbation bound);
#  - boundary_layer_smc (explicit and implicit): Lambda = omega, K as first_order_smc,
#    phi = h K lambda_max(M^-1(q0)) = 1e-3 x 4 x 14.38 (twice the smallest layer the explicit
#    law holds);
#  - adaptive_smc (explicit and implicit relay): Lambda = omega, the defaults (K0 = 1 N m,
#    Kbar = 2000, mu = 0.1 N m) with the band epsilon = 0.05 rad/s (the sampled relay's swing
#    h K lambda_max(M^-1) must stay inside it);
#  - ssosm, issosm: surface slope m = omega, alpha* = 0.9, U_max = 630 rad/s^3 (Ferrara's
#    Table I joint 1) on every joint, t0 = 0.1 s; issosm's transient ends at tf = 1 s with
#    sdot(t0) = 0 (the differentiator's value is mostly noise, docs/ferrara2015.md).
name: compare_edda
description: >-
  robosmc compare: every controller family on EDDA (2 DOF, stand-in theta), one reference, one
  noise sequence, one disturbance, gains at omega = 10 rad/s.
plant:
  type: edda
initial_state:
  q: [0.0, 0.0]
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
trajectory:
  type: sinusoid
  offset: [0.25, 0.25]
  amplitude: [0.25, 0.25]
  omega: [2.0, 2.0]
  phase: [-1.5707963267948966, -1.5707963267948966]
sample_time: 0.001
duration: 4.0
seed: 1
sensors:
  position_noise_std: 1.0e-5
  velocity_noise_std: 1.0e-3
torque_disturbances:
  - kind: sinusoid
    amplitude: 2
    frequency: 5.0
controllers:
  - {name: pd, type: pd, kp: [180.572, 36.58],
     kd: [36.1144, 7.316],
     gravity_compensation: true}
  - {name: computed_torque, type: computed_torque, kp: 100.0, kd: 20.0}
  - {name: inner_loop_pd, type: inner_loop_pd, kp: 100.0, kd: 20.0}
  - {name: first_order_smc, type: first_order_smc, Lambda: 10.0, K: 4}
  - {name: FFOTSMCSPO, type: ffotsmc_spo, preset: FFOTSMCSPO, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: [1.80572, 0.3658],
     c_o: [0, 0]}
  - {name: SMCSPO, type: ffotsmc_spo, preset: SMCSPO, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: [1.80572, 0.3658],
     c_o: [0, 0]}
  - {name: galicki_tsm, type: galicki_tsm, robust_term: implicit, derivatives: exact,
     alpha0_const: 2, alpha0_position: 0.0, alpha0_velocity: 0.0,
     alpha1_const: 10, alpha1_velocity: 0.0, alpha1_acceleration: 0.0}
  - {name: ssosm, type: ssosm, m: 10.0, alpha_star: 0.9, u_max: 630.0, t0: 0.1}
  - {name: issosm, type: issosm, m: 10.0, alpha_star: 0.9, u_max: 630.0, t0: 0.1, tf: 1.0,
     sdot_start: zero}
  - {name: super_twisting_explicit, type: super_twisting, discretization: explicit,
     Lambda: 10.0, L: [148, 345]}
  - {name: super_twisting_implicit, type: super_twisting, discretization: implicit,
     Lambda: 10.0, L: [148, 345]}
  - {name: adaptive_super_twisting_explicit, type: adaptive_super_twisting,
     discretization: explicit, Lambda: 10.0}
  - {name: adaptive_super_twisting_implicit, type: adaptive_super_twisting,
     discretization: implicit, Lambda: 10.0}
  - {name: boundary_layer_smc_explicit, type: boundary_layer_smc, discretization: explicit,
     Lambda: 10.0, K: 4, phi: 0.0575}
  - {name: boundary_layer_smc_implicit, type: boundary_layer_smc, discretization: implicit,
     Lambda: 10.0, K: 4, phi: 0.0575}
  - {name: adaptive_smc_explicit, type: adaptive_smc, discretization: explicit, Lambda: 10.0,
     epsilon: 0.05}
  - {name: adaptive_smc_implicit, type: adaptive_smc, discretization: implicit, Lambda: 10.0,
     epsilon: 0.05}
