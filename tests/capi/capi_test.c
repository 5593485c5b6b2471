/* The C API from C (compiled by the C compiler): controllers from the scenario text of
 * capi_shared.h, from a bundled scenario file and from that file's text run a short loop each,
 * writing every torque (as C99 hex floats, exact) to the file argv[2] for capi_crosscheck_test.cpp
 * to recompute with the controllers called directly; then every error path: bad YAML, an unknown
 * controller, a missing file, wrong sizes, NULL pointers, NaN input (the last torque held),
 * signals; the guards' counts and a switch of controller on request. Usage: capi_test SCENARIO_FILE TORQUES_OUT. Exit status 0 when every check held. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capi_shared.h"
#include "robosmc/c/robosmc.h"

static int failures = 0;

#define CHECK(condition)                                                           \
  do {                                                                             \
    if (!(condition)) {                                                            \
      fprintf(stderr, "capi_test.c:%d: check failed: %s\n", __LINE__, #condition); \
      ++failures;                                                                  \
    }                                                                              \
  } while (0)

/* runs ROBOSMC_CAPI_SAMPLES updates from the scenario's initial state, writing "label k tau..." */
static void run_loop(robosmc_controller* c, const char* label, FILE* out) {
  double q[8], qdot[8], q_d[8], qd_dot[8], qd_ddot[8], qd_dddot[8], tau[8];
  const size_t n = robosmc_dof(c);
  int k;
  size_t i;
  CHECK(n > 0 && n <= 8);
  CHECK(robosmc_reset(c, 0.0, NULL, NULL, 0) == ROBOSMC_OK);
  for (k = 0; k < ROBOSMC_CAPI_SAMPLES; ++k) {
    robosmc_capi_inputs(k, n, q, qdot, q_d, qd_dot, qd_ddot, qd_dddot);
    CHECK(robosmc_update(c, 0.001 * (double)k, q, qdot, q_d, qd_dot, qd_ddot, qd_dddot, n, tau) ==
          ROBOSMC_OK);
    fprintf(out, "%s %d", label, k);
    for (i = 0; i < n; ++i) fprintf(out, " %a", tau[i]);
    fprintf(out, "\n");
  }
}

static void error_paths(robosmc_controller* c) {
  double q[2] = {0.1, 0.2}, qdot[2] = {0, 0}, r[2] = {0, 0}, tau[2], held[2], before[2];
  double values[16];
  robosmc_controller* none = NULL;
  size_t i, count;

  /* bad YAML: the message names the source and the line */
  CHECK(robosmc_create_from_yaml("plant: [unclosed", NULL, &none) == ROBOSMC_ERROR_BAD_SCENARIO);
  CHECK(none == NULL);
  CHECK(strstr(robosmc_last_error(NULL), "(yaml string)") != NULL);
  CHECK(robosmc_create_from_yaml("name: x\n", NULL, &none) == ROBOSMC_ERROR_BAD_SCENARIO);
  CHECK(strstr(robosmc_last_error(NULL), "missing key 'plant'") != NULL);
  /* an unknown controller: named, with the ones there are */
  CHECK(robosmc_create_from_yaml(robosmc_capi_scenario, "pdd", &none) ==
        ROBOSMC_ERROR_UNKNOWN_CONTROLLER);
  CHECK(none == NULL);
  CHECK(strstr(robosmc_last_error(NULL), "no controller named 'pdd' (the scenario has: smc, pd)") !=
        NULL);
  /* a missing file */
  CHECK(robosmc_create_from_file("/nonexistent/scenario.yaml", NULL, &none) ==
        ROBOSMC_ERROR_BAD_SCENARIO);
  CHECK(strstr(robosmc_last_error(NULL), "/nonexistent/scenario.yaml") != NULL);
  /* NULL pointers */
  CHECK(robosmc_create_from_yaml(NULL, NULL, &none) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(robosmc_create_from_yaml(robosmc_capi_scenario, NULL, NULL) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(robosmc_update(NULL, 0.0, q, qdot, r, r, r, r, 2, tau) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(strstr(robosmc_last_error(NULL), "robosmc_update: controller is NULL") != NULL);
  CHECK(robosmc_update(c, 0.0, q, qdot, r, r, NULL, r, 2, tau) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(strcmp(robosmc_last_error(c), "robosmc_update: qd_ddot is NULL") == 0);
  CHECK(robosmc_update(c, 0.0, q, qdot, r, r, r, r, 2, NULL) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(robosmc_reset(c, 0.0, q, NULL, 2) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(robosmc_reset(NULL, 0.0, NULL, NULL, 0) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(robosmc_dof(NULL) == 0);
  CHECK(robosmc_status(NULL) == ROBOSMC_STATUS_NOT_CONFIGURED);
  CHECK(robosmc_signal_count(NULL) == 0);
  CHECK(robosmc_signal_name(NULL, 0) == NULL);
  robosmc_destroy(NULL);

  /* wrong sizes: nothing written */
  CHECK(robosmc_reset(c, 0.0, q, qdot, 2) == ROBOSMC_OK);
  CHECK(robosmc_update(c, 0.0, q, qdot, r, r, r, r, 2, held) == ROBOSMC_OK);
  CHECK(robosmc_status(c) == ROBOSMC_STATUS_OK || robosmc_status(c) == ROBOSMC_STATUS_SATURATED);
  tau[0] = tau[1] = 7.0;
  CHECK(robosmc_update(c, 0.001, q, qdot, r, r, r, r, 3, tau) == ROBOSMC_ERROR_SIZE_MISMATCH);
  CHECK(tau[0] == 7.0 && tau[1] == 7.0);
  CHECK(strcmp(robosmc_last_error(c), "robosmc_update: n = 3, the controller has 2 joints") == 0);
  CHECK(robosmc_reset(c, 0.0, q, qdot, 1) == ROBOSMC_ERROR_SIZE_MISMATCH);

  /* NaN (and inf) input: ok as a call, the status says so, the last torque is written */
  memcpy(before, held, sizeof held);
  q[1] = nan("");
  CHECK(robosmc_update(c, 0.001, q, qdot, r, r, r, r, 2, tau) == ROBOSMC_OK);
  CHECK(robosmc_status(c) == ROBOSMC_STATUS_INPUT_NOT_FINITE);
  CHECK(strcmp(robosmc_status_string(robosmc_status(c)), "input_not_finite") == 0);
  CHECK(memcmp(tau, before, sizeof tau) == 0);
  q[1] = 0.2;
  r[0] = HUGE_VAL;
  CHECK(robosmc_update(c, 0.002, q, qdot, r, r, r, r, 2, tau) == ROBOSMC_OK);
  CHECK(robosmc_status(c) == ROBOSMC_STATUS_INPUT_NOT_FINITE);
  CHECK(memcmp(tau, before, sizeof tau) == 0);
  CHECK(isfinite(tau[0]) && isfinite(tau[1]));

  /* the names of statuses and results */
  CHECK(strcmp(robosmc_status_string(ROBOSMC_STATUS_OK), "ok") == 0);
  CHECK(strcmp(robosmc_status_string(ROBOSMC_STATUS_NOT_CONFIGURED), "not_configured") == 0);
  CHECK(strcmp(robosmc_status_string(99), "unknown") == 0);
  CHECK(strcmp(robosmc_status_string(-1), "unknown") == 0);
  CHECK(strcmp(robosmc_result_string(ROBOSMC_ERROR_SIZE_MISMATCH), "size_mismatch") == 0);
  CHECK(strcmp(robosmc_result_string(42), "unknown") == 0);

  /* signals: names and values, sizes checked */
  count = robosmc_signal_count(c);
  CHECK(count > 0 && count <= 16);
  for (i = 0; i < count; ++i) CHECK(robosmc_signal_name(c, i) != NULL);
  CHECK(robosmc_signal_name(c, count) == NULL);
  CHECK(strcmp(robosmc_signal_name(c, 0), "s_1") == 0);
  CHECK(robosmc_signals(c, values, count) == ROBOSMC_OK);
  for (i = 0; i < count; ++i) CHECK(isfinite(values[i]));
  CHECK(robosmc_signals(c, values, count + 1) == ROBOSMC_ERROR_SIZE_MISMATCH);
  CHECK(robosmc_signals(c, NULL, count) == ROBOSMC_ERROR_NULL_ARGUMENT);
}

/* the guards' counts since the last reset: the NaN at t = 0.001 and the inf at 0.002 above */
static void status_counts(robosmc_controller* c) {
  long count = -1;
  double first_t = 0.0;
  CHECK(robosmc_status_count(c, ROBOSMC_STATUS_INPUT_NOT_FINITE, &count, &first_t) == ROBOSMC_OK);
  CHECK(count == 2);
  CHECK(first_t == 0.001);
  CHECK(robosmc_status_count(c, ROBOSMC_STATUS_SAMPLE_TIME_BACKWARDS, &count, &first_t) ==
        ROBOSMC_OK);
  CHECK(count == 0 && isnan(first_t));
  CHECK(robosmc_status_count(c, ROBOSMC_STATUS_OK, NULL, NULL) == ROBOSMC_OK);
  CHECK(robosmc_status_count(c, 14, &count, NULL) == ROBOSMC_ERROR_BAD_ARGUMENT);
  CHECK(strcmp(robosmc_last_error(c), "robosmc_status_count: status = 14 must be in [0, 14)") == 0);
  CHECK(robosmc_status_count(NULL, 0, &count, NULL) == ROBOSMC_ERROR_NULL_ARGUMENT);
  CHECK(strcmp(robosmc_result_string(ROBOSMC_ERROR_BAD_ARGUMENT), "bad_argument") == 0);
  /* not a switch */
  CHECK(robosmc_request_switch(c) == ROBOSMC_ERROR_BAD_ARGUMENT);
  CHECK(strstr(robosmc_last_error(c), "not a switch") != NULL);
}

/* a `type: switch` (PD, then computed torque) switched on request: at the next update */
static void switch_on_request(void) {
  static const char yaml[] =
      "name: capi_switch\n"
      "plant: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.5]}\n"
      "trajectory: {type: constant, q: [0.0, 0.0]}\n"
      "sample_time: 0.001\n"
      "duration: 0.1\n"
      "controllers:\n"
      "  - {name: homing, type: switch, at: .inf, first: {type: pd}, then: {type: computed_torque}}\n";
  double q[2] = {0.1, 0.2}, zero[2] = {0, 0}, tau[2], switched;
  robosmc_controller* c = NULL;
  int k;
  CHECK(robosmc_create_from_yaml(yaml, NULL, &c) == ROBOSMC_OK);
  if (!c) {
    fprintf(stderr, "capi_test: %s\n", robosmc_last_error(NULL));
    return;
  }
  CHECK(robosmc_signal_count(c) == 1);
  CHECK(strcmp(robosmc_signal_name(c, 0), "switched") == 0);
  for (k = 0; k < 10; ++k) {
    if (k == 5) CHECK(robosmc_request_switch(c) == ROBOSMC_OK);
    CHECK(robosmc_update(c, 0.001 * (double)k, q, zero, zero, zero, zero, zero, 2, tau) ==
          ROBOSMC_OK);
    CHECK(robosmc_signals(c, &switched, 1) == ROBOSMC_OK);  /* PD and CT have no signals */
    CHECK(switched == (k >= 5 ? 1.0 : 0.0));
  }
  robosmc_destroy(c);
}

/* the bytes of the file at `path`, NUL-terminated, in a malloc'd buffer (NULL when unreadable) */
static char* read_text(const char* path) {
  FILE* in = fopen(path, "rb");
  char* text = NULL;
  long size;
  if (!in) return NULL;
  if (fseek(in, 0, SEEK_END) == 0 && (size = ftell(in)) >= 0 && fseek(in, 0, SEEK_SET) == 0) {
    text = (char*)malloc((size_t)size + 1);
    if (text && fread(text, 1, (size_t)size, in) == (size_t)size) {
      text[size] = '\0';
    } else {
      free(text);
      text = NULL;
    }
  }
  fclose(in);
  return text;
}

int main(int argc, char** argv) {
  robosmc_controller *first = NULL, *pd = NULL, *from_file = NULL, *from_text = NULL;
  char* bundled_text;
  FILE* out;
  if (argc != 3) {
    fprintf(stderr, "usage: capi_test SCENARIO_FILE TORQUES_OUT\n");
    return 2;
  }
  out = fopen(argv[2], "w");
  if (!out) {
    perror(argv[2]);
    return 2;
  }
  /* from the text: the first controller, and one by name */
  CHECK(robosmc_create_from_yaml(robosmc_capi_scenario, NULL, &first) == ROBOSMC_OK);
  CHECK(robosmc_create_from_yaml(robosmc_capi_scenario, "pd", &pd) == ROBOSMC_OK);
  /* from a file: its first controller; and the same bundled file's text, a controller by name */
  CHECK(robosmc_create_from_file(argv[1], NULL, &from_file) == ROBOSMC_OK);
  bundled_text = read_text(argv[1]);
  CHECK(bundled_text != NULL);
  if (bundled_text) {
    CHECK(robosmc_create_from_yaml(bundled_text, "sta_implicit", &from_text) == ROBOSMC_OK);
    free(bundled_text);
  }
  if (!first || !pd || !from_file || !from_text) {
    fprintf(stderr, "capi_test: %s\n", robosmc_last_error(NULL));
    return 1;
  }
  CHECK(strcmp(robosmc_name(first), "smc") == 0);
  CHECK(strcmp(robosmc_name(pd), "pd") == 0);
  CHECK(robosmc_dof(first) == 2);
  CHECK(robosmc_sample_time(first) == 0.001);
  CHECK(strcmp(robosmc_last_error(first), "") == 0);

  run_loop(first, "yaml_first", out);
  run_loop(pd, "yaml_pd", out);
  run_loop(from_file, "file_first", out);
  run_loop(from_text, "text_sta_implicit", out);
  fclose(out);

  error_paths(first);
  status_counts(first);
  switch_on_request();

  robosmc_destroy(first);
  robosmc_destroy(pd);
  robosmc_destroy(from_file);
  robosmc_destroy(from_text);
  if (failures) fprintf(stderr, "capi_test: %d checks failed\n", failures);
  return failures ? 1 : 0;
}
