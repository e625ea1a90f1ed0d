// Eigen vectors and matrices as JSON lists (a matrix as a list of rows), as
// the saved models of every family hold them (docs/results.md, "models/").
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace tadell {

inline nlohmann::json VectorJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

inline nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(VectorJson(m.row(i).transpose()));
  return a;
}

}  // namespace tadell
