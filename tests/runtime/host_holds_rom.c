/* A host that keeps a ROM open (iq_open_file memory-maps it) while another program rewrites the
 * same path, e.g. `isoquad rom ... -o ROM` with other options:
 *
 *   host_holds_rom ROM COMMAND [ARGS...]
 *
 * Opens ROM, evaluates it at its default parameters, runs COMMAND and waits for it, evaluates the
 * open model again and requires the same floats bit for bit (a rewrite in place would end the
 * host with SIGBUS or change its geometry). Then opens ROM anew and requires different geometry
 * or mode count, so the rewrite really happened (else the test could not fail). Exit 0 if all
 * hold; messages on stderr name what failed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "isoquad.h"

static float* evaluate(const iq_model* m, size_t* count) {
  const size_t d = iq_parameter_count(m), n = 3 * iq_vertex_count(m);
  double* params = malloc((d ? d : 1) * sizeof(double));
  float* positions = malloc(n * sizeof(float));
  if (!params || !positions || iq_default_parameters(m, params, d) != IQ_OK ||
      iq_eval(m, params, d, NULL, positions, n, NULL, 0, NULL) != IQ_OK) {
    fprintf(stderr, "host_holds_rom: evaluation failed\n");
    exit(1);
  }
  free(params);
  *count = n;
  return positions;
}

static iq_model* open_rom(const char* path) {
  iq_model* m = NULL;
  iq_error err;
  if (iq_open_file(path, NULL, &m, &err) != IQ_OK) {
    fprintf(stderr, "host_holds_rom: %s\n", err.message);
    exit(1);
  }
  return m;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: host_holds_rom ROM COMMAND [ARGS...]\n");
    return 2;
  }
  iq_model* held = open_rom(argv[1]);
  size_t n_before, n_after, n_new;
  float* before = evaluate(held, &n_before);
  const size_t modes_before = iq_mode_count(held);

  pid_t child = fork();
  if (child == 0) {
    execvp(argv[2], argv + 2);
    _exit(127);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fprintf(stderr, "host_holds_rom: the rewriting command failed (status %d)\n", status);
    return 1;
  }

  float* after = evaluate(held, &n_after);
  if (n_after != n_before || memcmp(before, after, n_before * sizeof(float)) != 0 ||
      iq_mode_count(held) != modes_before) {
    fprintf(stderr, "host_holds_rom: FAIL: the open model's geometry changed under the host\n");
    return 1;
  }
  iq_model* fresh = open_rom(argv[1]);
  float* now = evaluate(fresh, &n_new);
  const int changed = n_new != n_before || iq_mode_count(fresh) != modes_before ||
                      memcmp(before, now, n_before * sizeof(float)) != 0;
  if (!changed) {
    fprintf(stderr, "host_holds_rom: FAIL: the file was not rewritten with another model (nothing tested)\n");
    return 1;
  }
  printf("host kept its model (%zu modes, %zu floats identical) while %s was rewritten (now %zu modes)\n",
         modes_before, n_before, argv[1], iq_mode_count(fresh));
  free(before);
  free(after);
  free(now);
  iq_close(fresh);
  iq_close(held);
  return 0;
}
