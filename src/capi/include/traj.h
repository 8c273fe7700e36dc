/* traj's C interface (docs/library.md "The C interface"): for C, and for any
 * language with a C foreign-function interface (C#, Rust, Python's ctypes, Godot,
 * Unity). Every function may be called from any number of threads at once; none
 * aborts: an error is a message through `error`.
 *
 * Link: pkg-config --cflags --libs traj (libtraj.so, which exports these functions
 * alone), or CMake's find_package(traj CONFIG REQUIRED) and the target traj::c
 * (the static libtraj.a). */
#ifndef TRAJ_H
#define TRAJ_H

#include <stddef.h>

#if defined(__GNUC__)
#define TRAJ_C_API __attribute__((visibility("default")))
#else
#define TRAJ_C_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* --- JSON in, JSON out: what the command line prints. -------------------------
 * scenario_json is the text of a scenario file (docs/scenario-format.md): one
 * object, or an array of them. Relative file names in it (drag.cd_table,
 * rocket.motor) resolve against the current directory, then the installed data.
 * On success the result is a NUL-terminated string to release with traj_free,
 * and *error (when error is not NULL) is set to NULL. On failure the result is
 * NULL and *error is the one-line message the CLI prints, also released with
 * traj_free. For an array, the first invalid scenario fails the whole call. */

/* The summary JSON of `traj summary` (one line per scenario, each ending in '\n'). */
TRAJ_C_API char *traj_summary(const char *scenario_json, char **error);

/* The trajectory JSON of `traj run --format json`: {"summary":...,"trajectory":[...]}
 * per scenario, one line each. interval: seconds between rows; 0 takes the
 * scenario's output.interval, else the CLI's default. */
TRAJ_C_API char *traj_run(const char *scenario_json, double interval, char **error);

/* The same for a scenario file (a JSON document, an array, or JSON Lines; "-" is not
 * stdin here), read as the CLI reads it: messages name the file, and relative file
 * names in it resolve against its directory. An unreadable file is an error too. */
TRAJ_C_API char *traj_summary_file(const char *path, char **error);
TRAJ_C_API char *traj_run_file(const char *path, double interval, char **error);

/* Releases a string returned by traj_summary, traj_run or their _file forms, or an error message. NULL is fine. */
TRAJ_C_API void traj_free(char *text);

/* --- One shot, no JSON: for a game's loop. ------------------------------------
 * SI units, y up, the ground the plane y = ground. Nothing is allocated for the
 * caller, and nothing is kept between calls. */

typedef struct traj_shot {
  double position[3];  /* m, launch point */
  double velocity[3];  /* m/s, launch velocity */
  double mass;         /* kg, > 0 */
  double area;         /* m^2, frontal area for drag and lift; 0 with cd 0: no drag */
  double cd;           /* drag coefficient, >= 0 (quadratic drag 1/2 rho v^2 A C_D) */
  double spin[3];      /* rad/s, the spin vector (axis times rate); all 0: no Magnus lift */
  double cl;           /* lift coefficient of the spin (F = 1/2 rho v^2 A C_L, along spin x v) */
  double air_density;  /* kg/m^3, > 0 when there is drag or spin (1.225 at sea level) */
  double wind[3];      /* m/s */
  double gravity;      /* m/s^2, > 0, along -y (9.8 is the book's) */
  double ground;       /* m, altitude of the impact plane, below the launch point */
  double max_time;     /* s, > 0: the run ends there if it has not landed */
} traj_shot;

/* A sample of the flight. */
typedef struct traj_sample {
  double t;            /* s */
  double position[3];  /* m */
  double velocity[3];  /* m/s */
} traj_sample;

/* How a run ended (the summary's status). */
enum {
  TRAJ_STATUS_IMPACT = 0,    /* reached the ground plane descending */
  TRAJ_STATUS_MAX_TIME = 1,  /* ran out of max_time */
  TRAJ_STATUS_OTHER = 2      /* the integrator stopped (non-finite state, step underflow, steps) */
};

typedef struct traj_result {
  int status;                 /* TRAJ_STATUS_* */
  double time_of_flight;      /* s, launch to impact (status impact), else the time reached */
  double range;               /* m, horizontal distance from launch to the final point */
  double apex_height;         /* m, highest y (the launch y when it never rises) */
  double final_position[3];   /* m, the impact point, or where the run stopped */
  double final_velocity[3];   /* m/s */
  double max_speed;           /* m/s */
  size_t sample_count;        /* samples written to the caller's buffer */
  size_t samples_dropped;     /* samples that did not fit in it (the last one is always the final point) */
} traj_result;

/* Flies one shot: the closed form when there is neither drag nor spin, else the
 * adaptive integrator (dop853, as the CLI). When samples is not NULL and capacity
 * > 0, up to capacity samples are written: the launch, one every `interval`
 * seconds (interval > 0; 0: launch and final point only), and the final point,
 * which always takes the last slot. Returns 0 on success; on bad input returns
 * non-zero and sets *error (when error is not NULL) to a static message, never
 * to be freed (on success *error is NULL). No JSON, no lock, and nothing for the
 * caller to free: the shot and the buffers are the caller's (the solver itself
 * keeps its small working state on the stack and the heap, as solve() does). */
TRAJ_C_API int traj_solve(const traj_shot *shot, double interval, traj_sample *samples, size_t capacity,
                          traj_result *result, const char **error);

/* The library's version, "0.1.0". */
TRAJ_C_API const char *traj_version(void);

#ifdef __cplusplus
}
#endif

#endif /* TRAJ_H */
