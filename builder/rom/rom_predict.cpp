#include "rom/rom.h"

#include <stdexcept>

namespace isoquad::rom {

Eigen::VectorXd normalisedPoint(const Rom& rom, const Eigen::VectorXd& raw) {
  if (raw.size() != Eigen::Index(rom.parameters.size()))
    throw std::invalid_argument("ROM has " + std::to_string(rom.parameters.size()) + " parameters, got " +
                                std::to_string(raw.size()) + " values");
  Eigen::VectorXd x(raw.size());
  for (Eigen::Index d = 0; d < raw.size(); ++d) {
    const ParameterSpec& p = rom.parameters[size_t(d)];
    x(d) = (raw(d) - p.min) / (p.max - p.min);
  }
  return x;
}

Eigen::VectorXd predictCoefficients(const Rom& rom, const Eigen::VectorXd& raw) {
  const Eigen::VectorXd x = normalisedPoint(rom, raw);
  Eigen::VectorXd c(rom.modeCount());
  for (int k = 0; k < rom.modeCount(); ++k) c(k) = predict(rom.interpolants[size_t(k)], rom.training, x);
  return c;
}

Eigen::VectorXd predictPositions(const Rom& rom, const Eigen::VectorXd& raw) {
  return rom.mean + rom.modes * predictCoefficients(rom, raw);
}

}  // namespace isoquad::rom
