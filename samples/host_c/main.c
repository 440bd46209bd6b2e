/* iq_host_c: opens a ROM, prints its parameters, sweeps one parameter from min to max
 * (writing a GLB per step), writes the whole family as a morph-target GLB, and reports the
 * predicted uncertainty along the sweep. Plain C99, links only the isoquad runtime.
 *
 * usage: iq_host_c MODEL.iqrom PARAMETER OUT_PREFIX [STEPS]
 *   writes OUT_PREFIX_sweep_<i>.glb (i = 0..STEPS-1, default 5) and OUT_PREFIX_morph.glb
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isoquad.h"

static int fail(const char* what, iq_status s) {
  fprintf(stderr, "iq_host_c: %s: %s\n", what, iq_status_message(s));
  return 1;
}

int main(int argc, char** argv) {
  iq_model* model = NULL;
  iq_error err;
  iq_parameter_info info;
  iq_uncertainty u;
  double* params;
  float* positions;
  size_t d, D, N, i, steps = 5;
  long sweep;
  char path[4096];
  iq_export_options options;
  iq_status s;

  if (argc < 4 || argc > 5) {
    fprintf(stderr, "usage: iq_host_c MODEL.iqrom PARAMETER OUT_PREFIX [STEPS]\n");
    return 2;
  }
  if (argc == 5) steps = (size_t)strtoul(argv[4], NULL, 10);
  if (steps < 2) steps = 2;
  if (iq_version() != IQ_VERSION) fprintf(stderr, "iq_host_c: warning: header/runtime version mismatch\n");
  if (iq_open_file(argv[1], NULL, &model, &err) != IQ_OK) {
    fprintf(stderr, "iq_host_c: %s\n", err.message);
    return 1;
  }
  D = iq_parameter_count(model);
  N = iq_vertex_count(model);
  printf("%s: %lu vertices, %lu quads, %lu modes, %lu parameters\n", argv[1], (unsigned long)N,
         (unsigned long)iq_quad_count(model), (unsigned long)iq_mode_count(model), (unsigned long)D);
  for (d = 0; d < D; ++d) {
    iq_get_parameter(model, d, &info);
    printf("parameter %lu: %s [%s] in [%g, %g], default %g\n", (unsigned long)d, info.name, info.unit,
           info.min, info.max, info.default_value);
  }
  sweep = iq_find_parameter(model, argv[2]);
  if (sweep < 0) {
    fprintf(stderr, "iq_host_c: %s has no parameter '%s'\n", argv[1], argv[2]);
    iq_close(model);
    return 1;
  }
  params = (double*)malloc(D * sizeof(double));
  positions = (float*)malloc(3 * N * sizeof(float));
  if (!params || !positions) {
    iq_close(model);
    return fail("allocation", IQ_ERR_NO_MEMORY);
  }
  iq_default_parameters(model, params, D);
  iq_get_parameter(model, (size_t)sweep, &info);
  memset(&options, 0, sizeof options);
  for (i = 0; i < steps; ++i) {
    params[sweep] = info.min + (info.max - info.min) * (double)i / (double)(steps - 1);
    s = iq_eval(model, params, D, NULL, positions, 3 * N, NULL, 0, NULL);
    if (s != IQ_OK) return fail("eval", s);
    snprintf(path, sizeof path, "%s_sweep_%lu.glb", argv[3], (unsigned long)i);
    s = iq_write_glb_file(model, params, D, &options, path);
    if (s != IQ_OK) return fail(path, s);
    printf("%s = %g: vertex 0 at (%g, %g, %g)", info.name, params[sweep], positions[0], positions[1],
           positions[2]);
    if (iq_eval_uncertainty(model, params, D, NULL, &u, NULL) == IQ_OK)
      printf(", uncertainty %g %s RMS", u.total_rms, iq_length_unit(model));
    printf(", wrote %s\n", path);
  }
  iq_default_parameters(model, params, D);
  options.animate = 1;
  options.animate_parameter = (size_t)sweep;
  snprintf(path, sizeof path, "%s_morph.glb", argv[3]);
  s = iq_write_morph_glb_file(model, params, D, &options, path);
  if (s != IQ_OK) return fail(path, s);
  printf("wrote %s (morph targets, animation sweeping %s)\n", path, info.name);
  free(positions);
  free(params);
  iq_close(model);
  return 0;
}
