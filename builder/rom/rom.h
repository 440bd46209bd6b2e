#pragma once
// A reduced order model in memory: what the ROM file holds (formats/isoquad_rom.fbs), in
// double precision. positions(x) = mean + modes * c(x), c_k from interpolants[k].
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "quads/quad_mesh.h"
#include "rom/interpolant.h"

namespace isoquad::rom {

struct ParameterSpec {
  std::string name, unit;
  double min = 0, max = 1, default_value = 0.5;
  double period = 0;  // > 0: cyclic, in parameter units
};

struct RomErrors {
  double loo_rms_length = 0, loo_max_length = 0;  // leave-one-out vertex errors (length units)
  double bbox_diagonal = 0;                       // of the mean shape
  Eigen::VectorXd projection_rms;                 // k = 0..K
  double truncation_rms = 0;                      // projection_rms[K]
  double captured_energy = 0;
  Eigen::VectorXd loo_rms_per_instance, loo_max_per_instance;  // n, not stored in the file
};

struct Provenance {
  std::string builder_version, created_utc, command_line, family;
  std::vector<std::pair<std::string, std::string>> inputs;  // path, sha256
};

struct Rom {
  std::vector<ParameterSpec> parameters;
  QuadMesh topology;                   // connectivity (positions unused)
  Eigen::VectorXd mean;                // 3N
  Eigen::MatrixXd modes;               // 3N x K
  Eigen::VectorXd singular_values;     // n
  InterpolationKind kind = InterpolationKind::Kriging;
  TrainingSet training;                // normalised points, normalised periods
  Eigen::MatrixXd coefficients;        // n x K
  std::vector<Interpolant> interpolants;  // K
  RomErrors errors;
  Provenance provenance;
  std::string length_unit;
  size_t vertexCount() const { return size_t(mean.size() / 3); }
  int modeCount() const { return int(modes.cols()); }
};

// Returns x normalised to [0,1]^D by the parameter ranges.
Eigen::VectorXd normalisedPoint(const Rom& rom, const Eigen::VectorXd& raw);
// Returns the K predicted mode coefficients at raw parameter values.
Eigen::VectorXd predictCoefficients(const Rom& rom, const Eigen::VectorXd& raw);
// Returns the 3N predicted coordinates (xyz interleaved) at raw parameter values.
Eigen::VectorXd predictPositions(const Rom& rom, const Eigen::VectorXd& raw);

}  // namespace isoquad::rom
