/* What the C API's C program (capi_test.c) and its C++ cross-check (capi_crosscheck_test.cpp)
 * share: the scenario text handed to robosmc_create_from_yaml and the inputs of every sample, so
 * both compute the same torques from the same bits. C89/C99 and C++. */
#ifndef ROBOSMC_TESTS_CAPI_SHARED_H
#define ROBOSMC_TESTS_CAPI_SHARED_H

#include <math.h>
#include <stddef.h>

/* the two-link arm with a model-based first-order SMC (first) and a PD */
static const char robosmc_capi_scenario[] =
    "name: capi_planar2\n"
    "plant:\n"
    "  type: planar_arm\n"
    "  lengths: [1.0, 0.8]\n"
    "  masses: [2.0, 1.5]\n"
    "  torque_limit: [60.0, 30.0]\n"
    "initial_state:\n"
    "  q: [0.1, -0.2]\n"
    "trajectory:\n"
    "  type: sinusoid\n"
    "  offset: [0.0, 0.0]\n"
    "  amplitude: [0.5, 0.3]\n"
    "  omega: [1.0, 2.0]\n"
    "  phase: [0.0, 0.0]\n"
    "sample_time: 0.001\n"
    "duration: 0.1\n"
    "controllers:\n"
    "  - name: smc\n"
    "    type: first_order_smc\n"
    "  - name: pd\n"
    "    type: pd\n"
    "    kp: [400.0, 200.0]\n"
    "    kd: [40.0, 20.0]\n";

/* samples each loop runs */
#define ROBOSMC_CAPI_SAMPLES 100

/* the measured state and the reference at sample k, n joints (at most 8) */
static void robosmc_capi_inputs(int k, size_t n, double* q, double* qdot, double* q_d,
                                double* qd_dot, double* qd_ddot, double* qd_dddot) {
  size_t i;
  const double t = 0.001 * (double)k;
  for (i = 0; i < n; ++i) {
    const double w = 1.0 + (double)i;
    q_d[i] = 0.5 * sin(w * t);
    qd_dot[i] = 0.5 * w * cos(w * t);
    qd_ddot[i] = -0.5 * w * w * sin(w * t);
    qd_dddot[i] = -0.5 * w * w * w * cos(w * t);
    q[i] = q_d[i] + 0.05 * cos(3.0 * t + (double)i);
    qdot[i] = qd_dot[i] - 0.15 * sin(3.0 * t + (double)i);
  }
}

#endif
