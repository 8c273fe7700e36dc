/* traj.h from 8 threads at once, for ThreadSanitizer (tests/capi/check_tsan.sh builds
 * it and the libraries with -fsanitize=thread): each thread runs traj_summary on
 * scenario texts, traj_summary_file on a shipped scenario, traj_solve with drag and
 * spin, and a bad scenario, and compares every answer with the one computed before
 * the threads started. Exit 0 when all are equal (and TSan reported nothing: it
 * makes the exit code non-zero on a race). Usage: threads SCENARIO_FILE */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <traj.h>

enum { kThreads = 8, kRounds = 4 };
static const char *kTexts[] = {
    "{\"launch\": {\"speed\": 50, \"angle\": 45}}",
    "{\"units\": \"english\", \"body\": {\"mass\": \"0.0459 kg\", \"diameter\": \"42.67 mm\"}, \"launch\": "
    "{\"speed\": \"171.5 mph\", \"angle\": 10.4}, \"drag\": {\"cd\": 0.25}, \"spin\": {\"rate\": \"2545 rpm\", "
    "\"model\": \"nathan\"}}",
    "[{\"launch\": {\"speed\": 30, \"angle\": 30}, \"drag\": {\"cd\": 0.47}, \"body\": {\"mass\": 1, \"radius\": 0.05}},"
    " {\"launch\": {\"speed\": 40, \"angle\": 20}}]",
};
enum { kTextCount = sizeof kTexts / sizeof kTexts[0] };
static char *expected[kTextCount];
static char *expected_file;
static const char *file;
static traj_shot shot;
static traj_result want;
static int mismatches[kThreads];

static int same(char *got, const char *want_text) {
  const int ok = got != NULL && want_text != NULL && strcmp(got, want_text) == 0;
  traj_free(got);
  return ok;
}

static void *work(void *arg) {
  const int t = *(const int *)arg;
  for (int k = 0; k < kRounds; ++k) {
    const int i = (t + k) % kTextCount;
    if (!same(traj_summary(kTexts[i], NULL), expected[i])) ++mismatches[t];
    if (!same(traj_summary_file(file, NULL), expected_file)) ++mismatches[t];
    traj_sample buf[32];
    traj_result r;
    if (traj_solve(&shot, 0.1, buf, 32, &r, NULL) != 0 || r.range != want.range) ++mismatches[t];
    char *error = NULL;
    if (traj_summary("{\"launch\": {\"speed\": -1}}", &error) != NULL || error == NULL ||
        strstr(error, "launch.speed") == NULL) {
      ++mismatches[t];
    }
    traj_free(error);
  }
  return NULL;
}

int main(int argc, char **argv) {
  if (argc != 2) return 2;
  file = argv[1];
  for (int i = 0; i < kTextCount; ++i) expected[i] = traj_summary(kTexts[i], NULL);
  expected_file = traj_summary_file(file, NULL);
  shot.velocity[0] = 40.0;
  shot.velocity[1] = 15.0;
  shot.mass = 0.045;
  shot.area = 0.00143;
  shot.cd = 0.25;
  shot.spin[2] = 300.0;
  shot.cl = 0.15;
  shot.air_density = 1.225;
  shot.gravity = 9.8;
  shot.max_time = 30.0;
  if (traj_solve(&shot, 0.0, NULL, 0, &want, NULL) != 0 || expected_file == NULL) return 1;
  pthread_t threads[kThreads];
  int ids[kThreads];
  for (int t = 0; t < kThreads; ++t) {
    ids[t] = t;
    pthread_create(&threads[t], NULL, work, &ids[t]);
  }
  int bad = 0;
  for (int t = 0; t < kThreads; ++t) {
    pthread_join(threads[t], NULL);
    bad += mismatches[t];
  }
  printf("%d threads x %d rounds: %d mismatches\n", kThreads, kRounds, bad);
  for (int i = 0; i < kTextCount; ++i) traj_free(expected[i]);
  traj_free(expected_file);
  return bad == 0 ? 0 : 1;
}
