/* The book's Table 6-1 shot (50 m/s at 45 deg, g = 9.8, same level) through traj.h,
 * built with pkg-config alone: traj_solve's range against the closed form to kTol
 * relative, traj_summary's JSON carrying a range, and a bad scenario's message. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <traj.h>

static int failures = 0;
static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "FAIL: %s\n", what);
    ++failures;
  }
}

int main(void) {
  const double kTol = 1e-12;
  const double v0 = 50.0, phi = 45.0 * 3.14159265358979323846 / 180.0, g = 9.8;
  const double closed = v0 * (2.0 * v0 * sin(phi) / g) * cos(phi);

  traj_shot shot = {0};
  shot.velocity[0] = v0 * cos(phi);
  shot.velocity[1] = v0 * sin(phi);
  shot.mass = 1.0;
  shot.gravity = g;
  shot.max_time = 60.0;
  traj_sample samples[16];
  traj_result r;
  const char *why = NULL;
  check(traj_solve(&shot, 0.5, samples, 16, &r, &why) == 0 && why == NULL, "traj_solve failed");
  const double rel = fabs(r.range - closed) / closed;
  printf("traj_solve: range %.15g m, closed form %.15g m, relative difference %.3g, %zu samples, %zu dropped\n",
         r.range, closed, rel, r.sample_count, r.samples_dropped);
  check(rel <= kTol, "traj_solve: range differs from the closed form");
  check(r.status == TRAJ_STATUS_IMPACT, "traj_solve: status is not impact");
  check(r.sample_count == 16 && samples[15].t == r.time_of_flight, "traj_solve: the last slot is not the impact");

  char *error = NULL;
  char *json = traj_summary("{\"launch\": {\"speed\": 50, \"angle\": 45}}", &error);
  check(json != NULL && error == NULL && strstr(json, "\"range\":255.1") != NULL, "traj_summary: no range 255.1");
  if (json) printf("traj_summary: %.60s...\n", json);
  traj_free(json);

  json = traj_summary("{\"launch\": {\"speed\": -5}}", &error);
  check(json == NULL && error != NULL, "traj_summary: a negative speed did not fail");
  if (error) printf("traj_summary error: %s\n", error);
  check(error != NULL && strstr(error, "launch.speed") != NULL, "traj_summary: the message does not name launch.speed");
  traj_free(error);

  check(traj_solve(&shot, -1.0, NULL, 0, &r, &why) != 0 && why != NULL && strstr(why, "interval") != NULL,
        "traj_solve: a negative interval did not fail with a message naming it");
  return failures == 0 ? 0 : 1;
}
