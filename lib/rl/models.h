// The RL protocol's results beside summary.json (docs/results.md): the saved
// models, the learners' coherence, and the conversion of its tables into the
// score tables that results/summary.h summarises.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "learners/learner.h"
#include "results/summary.h"
#include "rl/config.h"
#include "rl/protocol.h"
#include "rl/rows.h"

namespace tadell {

// The curve sets of curves.csv rows, in first-seen (phase, method) order,
// each with `trials` entries (a trial without rows is empty).
std::vector<CurveSet> CurveSets(const std::vector<CurveRow>& rows, int trials);

// zero_shot.csv rows as scores: the reward and jumpstart, and unstable when
// the closed loop's spectral radius is >= kUnstableSpectralRadius
// (control/stability.h).
std::vector<ZeroShotScore> ZeroShotScores(const std::vector<ZeroShotRow>& rows);

// {"trial", "L", "D", "K"}: the mutual coherence of L, D and K = [L; D].
nlohmann::json Coherence(const LearnedModel& model, int trial);

// A saved model (models/<method>_trial<r>.json): L (and D), and for every
// training task its latest alpha, Gamma, phi, s, rho and theta = L s; for
// every test task its phi, zero-shot code s and theta (with a zero-shot
// guard also s_unguarded, the code before it; the guard's name is
// zero_shot_guard). Beside them the
// settings that made those inputs, from `config`: pg.gamma_weight and the
// Gamma batch's episode length, and for descriptor methods
// descriptor.constant and how rho(t) was set (rho_auto, rho_scale), so the
// file alone re-computes L and D and says what its Gamma, rho and phi are.
nlohmann::json ModelJson(const std::string& method, int trial, const LearnedModel& model,
                         const ExperimentConfig& config, const std::vector<Presentation>& stream,
                         const std::vector<Eigen::VectorXd>& train_phi,
                         const std::vector<Eigen::VectorXd>& test_phi,
                         const std::vector<ZeroShotPolicy>* zero_shot);

}  // namespace tadell
