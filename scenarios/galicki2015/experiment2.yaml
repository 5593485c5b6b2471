name: galicki2015_experiment2
description: >-
  Galicki 2015, experiment 2: experiment 1 plus Coulomb friction 5 sign(q') on both joints,
  unknown to the controllers. EDDA (STAND-IN theta, NOTES.md §2) tracking q_d = (cos t, sin t)
  from q(0) = (-pi/4, pi/4) under the unbounded disturbance D = -2(q - q(0)) - 2 q'; the paper's
  gains; literal and implicit u_r with exact derivatives and with the differentiator, and the
  first-order SMC baseline.
# The paper writes D on the left of M q'' + H + G + D = v, so the torque-side disturbance is
# -D = +2 (q - q(0)) + 2 q': stiffness and damping -2 in robosmc's -K (q - q(0)) - D q' form.
plant:
  type: edda
  coulomb_friction: [5.0, 5.0]   # N·m: the paper's 5 sign(q'); the controllers ignore model friction
  # theta = (1.1030, 2.9362, 0.3658, 1.1712): a STAND-IN, not published
initial_state:
  q: [-0.7853981633974483, 0.7853981633974483]
  qdot: [0.0, 0.0]
trajectory:
  type: sinusoid
  amplitude: [1.0, 1.0]
  omega: [1.0, 1.0]
  phase: [1.5707963267948966, 0.0]   # (cos t, sin t)
sample_time: 1.0e-4   # s: the paper gives none (see docs/galicki2015.md, the step sweep)
duration: 8.0         # s
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
torque_disturbances:
  - kind: spring_damper
    stiffness: [-2.0, -2.0]
    damping: [-2.0, -2.0]
metrics:
  settling_band: 1.0e-3
controllers:
  - name: tsm_literal_exact
    type: galicki_tsm
    robust_term: literal
    derivatives: exact
  - name: tsm_implicit_exact
    type: galicki_tsm
    robust_term: implicit
    derivatives: exact
  - name: tsm_literal_diff
    type: galicki_tsm
    robust_term: literal
    derivatives: differentiator
  - name: tsm_implicit_diff
    type: galicki_tsm
    robust_term: implicit
    derivatives: differentiator
  - name: first_order_smc
    type: first_order_smc
figures:   # what is drawn together (docs/reports.md); the zoom omits the transient as Figs. 3-4 do
  - name: literal_vs_implicit
    title: literal u_r (12) against the implicit u_r, exact derivatives
    controllers: [tsm_literal_exact, tsm_implicit_exact]
  - name: implicit
    title: "Figs. 1-2: implicit u_r with exact derivatives and with the differentiator, first-order SMC"
    controllers: [tsm_implicit_exact, tsm_implicit_diff, first_order_smc]
    zoom: [5.0, 8.0]
