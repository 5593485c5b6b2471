/* robosmc's C API: a controller of a robosmc scenario behind an opaque handle, for C, MATLAB's
 * loadlibrary, Julia's ccall, Rust's FFI, Simulink S-functions and anything else that calls C
 * (docs/deployment.md, "The C API"). C89 and C99 compatible; the library is librobosmc_c.so.
 *
 * - A handle is made from a scenario document (YAML text or file, docs/scenarios.md): one of its
 *   controllers, by name or the first, built as `robosmc run` builds it (model-based ones get
 *   the scenario's plant model as their nominal model).
 * - No exception crosses this interface: every function returns a robosmc_result (or a value
 *   that says "none", documented per function); the message of the last error is
 *   robosmc_last_error(handle), or robosmc_last_error(NULL) for a create call or a NULL handle
 *   (kept per thread).
 * - robosmc_reset and robosmc_update are real-time safe: no allocation, no lock, bounded time.
 *   robosmc_update never writes a non-finite torque: on a non-finite input it writes the last
 *   finite torque and the status says input_not_finite.
 * - A handle is used by one thread at a time; different handles are independent.
 *
 * Usage:
 *   robosmc_controller* c = NULL;
 *   if (robosmc_create_from_file("scenario.yaml", NULL, &c) != ROBOSMC_OK) {
 *     fprintf(stderr, "%s\n", robosmc_last_error(NULL));
 *   }
 *   robosmc_reset(c, 0.0, q0, qdot0, n);
 *   robosmc_update(c, t, q, qdot, q_d, qd_dot, qd_ddot, qd_dddot, n, tau);   every sample
 *   robosmc_destroy(c);
 */
#ifndef ROBOSMC_C_ROBOSMC_H
#define ROBOSMC_C_ROBOSMC_H

#include <stddef.h>

#if defined(__GNUC__)
#define ROBOSMC_C_API __attribute__((visibility("default")))
#else
#define ROBOSMC_C_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* A controller and its buffers; made by robosmc_create_*, freed by robosmc_destroy. */
typedef struct robosmc_controller robosmc_controller;

/* What a call did. */
enum robosmc_result {
  ROBOSMC_OK = 0,
  ROBOSMC_ERROR_NULL_ARGUMENT = 1,      /* a required pointer was NULL */
  ROBOSMC_ERROR_BAD_SCENARIO = 2,       /* the YAML or file does not load (message: key, line) */
  ROBOSMC_ERROR_UNKNOWN_CONTROLLER = 3, /* no controller of that name in the scenario */
  ROBOSMC_ERROR_SIZE_MISMATCH = 4,      /* an array length is not robosmc_dof() (or the count) */
  ROBOSMC_ERROR_INTERNAL = 5,           /* anything else (e.g. out of memory); see the message */
  ROBOSMC_ERROR_BAD_ARGUMENT = 6        /* a value out of its range (the message names it) */
};

/* The controller's status after an update (robosmc::Status, core/status.hpp; same values). */
enum robosmc_status {
  ROBOSMC_STATUS_OK = 0,
  ROBOSMC_STATUS_OUTSIDE_LAYER = 1,
  ROBOSMC_STATUS_SATURATED = 2,   /* it clipped its command to a limit it knows */
  ROBOSMC_STATUS_LATE_SAMPLE = 3, /* dt above late_factor x the sample period; computed as usual */
  ROBOSMC_STATUS_BEYOND_MEMORY = 4,
  ROBOSMC_STATUS_LIPSCHITZ_INVALID = 5,
  ROBOSMC_STATUS_INPUT_OUT_OF_RANGE = 6, /* an implausible reading: the last torque was written */
  ROBOSMC_STATUS_INPUT_NOT_FINITE = 7,   /* NaN/inf input: the last finite torque was written */
  ROBOSMC_STATUS_OUTPUT_NOT_FINITE = 8, /* the law broke down: the last finite torque was written */
  ROBOSMC_STATUS_SAMPLE_TIME_REPEATED = 9,    /* t as the last sample's: the last torque held */
  ROBOSMC_STATUS_SAMPLE_TIME_BACKWARDS = 10,  /* t before the last sample's: held likewise */
  ROBOSMC_STATUS_SAMPLE_TIME_NOT_FINITE = 11, /* t NaN/inf: held likewise */
  ROBOSMC_STATUS_SIZE_MISMATCH = 12,
  ROBOSMC_STATUS_NOT_CONFIGURED = 13
};

/* Makes a controller from a scenario document given as YAML text (relative model paths resolve
 * against the current folder; bundled robots as for robosmc run). `controller_name`: one of the
 * scenario's controller names, or NULL for the first. On success *out is the handle; on error
 * *out is NULL and robosmc_last_error(NULL) says why. Not real-time. */
ROBOSMC_C_API int robosmc_create_from_yaml(const char* yaml, const char* controller_name,
                                           robosmc_controller** out);
/* The same from a scenario file (relative paths in it resolve against its folder). */
ROBOSMC_C_API int robosmc_create_from_file(const char* path, const char* controller_name,
                                           robosmc_controller** out);
/* Frees the handle (NULL: nothing). Not real-time. */
ROBOSMC_C_API void robosmc_destroy(robosmc_controller* controller);

/* Joints of the controller (0 for NULL). */
ROBOSMC_C_API size_t robosmc_dof(const robosmc_controller* controller);
/* The controller's name in the scenario and its sample time [s] (the scenario's sample_time);
 * "" and 0 for NULL. */
ROBOSMC_C_API const char* robosmc_name(const robosmc_controller* controller);
ROBOSMC_C_API double robosmc_sample_time(const robosmc_controller* controller);

/* Starts a run at t0 from the state q, qdot (n = robosmc_dof() entries each); q and qdot both
 * NULL: the scenario's initial state. Clears the held torque. Real-time safe. */
ROBOSMC_C_API int robosmc_reset(robosmc_controller* controller, double t0, const double* q,
                                const double* qdot, size_t n);

/* One control sample at time t [s]: the measured q [rad], qdot [rad/s], the reference q_d and
 * its first three derivatives, n = robosmc_dof() entries each, into tau [N m] (n entries).
 * ROBOSMC_OK when the controller ran (its status: robosmc_status()); on a NULL pointer or a wrong
 * n nothing is read or written. Real-time safe. */
ROBOSMC_C_API int robosmc_update(robosmc_controller* controller, double t, const double* q,
                                 const double* qdot, const double* q_d, const double* qd_dot,
                                 const double* qd_ddot, const double* qd_dddot, size_t n,
                                 double* tau);

/* The status of the last update (ROBOSMC_STATUS_OK after create and reset; NOT_CONFIGURED for
 * NULL), and a status's name ("ok", "input_not_finite", ...; "unknown" for another value). */
ROBOSMC_C_API int robosmc_status(const robosmc_controller* controller);
ROBOSMC_C_API const char* robosmc_status_string(int status);
/* A result's name ("ok", "null_argument", ...; "unknown" for another value). */
ROBOSMC_C_API const char* robosmc_result_string(int result);

/* How many updates since create or reset returned (or, for late_sample, also saw) `status`, and
 * the sample time of the first (NaN when none): the guards' counts, e.g. how many samples came
 * late or held the command on a corrupt reading. The scenario's `guards:` and sample time are
 * the controller's from create on. `count` and `first_t` may be NULL; a status out of range is
 * ROBOSMC_ERROR_BAD_ARGUMENT. Real-time safe. */
ROBOSMC_C_API int robosmc_status_count(const robosmc_controller* controller, int status,
                                       long* count, double* first_t);

/* A `type: switch` controller: its second controller takes over at the next update (without a
 * jump in torque). ROBOSMC_ERROR_BAD_ARGUMENT for a controller of another type. Any thread;
 * real-time safe. */
ROBOSMC_C_API int robosmc_request_switch(robosmc_controller* controller);

/* The controller's internal signals (e.g. "s_1"): how many, the i-th name (NULL when i is out
 * of range), and their current values into `values` (n = robosmc_signal_count() entries).
 * robosmc_signals is real-time safe. */
ROBOSMC_C_API size_t robosmc_signal_count(const robosmc_controller* controller);
ROBOSMC_C_API const char* robosmc_signal_name(const robosmc_controller* controller, size_t i);
ROBOSMC_C_API int robosmc_signals(const robosmc_controller* controller, double* values, size_t n);

/* The message of the handle's last error ("" if none); with NULL, the calling thread's last
 * error of a create call or of a call given a NULL handle. Valid until the next call that fails
 * on the same handle (or thread). */
ROBOSMC_C_API const char* robosmc_last_error(const robosmc_controller* controller);

#ifdef __cplusplus
}
#endif

#endif /* ROBOSMC_C_ROBOSMC_H */
