#pragma once
/// @file
/// The examples of Ji & Xiao (2000), Table 2 (Figs. 10 and 11), realised on cfplan models: the
/// paper's cube, L-shape and bar from `data/models/paper`, plus three prisms built here for the
/// CFs those cannot form (a wedge, an L with a slanted wall, an L with a knife edge). Used by
/// `cfplan bench sample`, the sampling Google Benchmark and the sampling tests (library
/// cfplan_bench_support, not installed).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/sampling/contact_sampler.h"

namespace cfplan {

/// One row of the paper's Table 2.
struct PaperExample {
  /// The paper's name of the CF, e.g. "{e-f, f-e}".
  std::string name;
  /// The paper's figure, e.g. "Fig. 11(d)".
  std::string figure;
  /// Degrees of freedom in the paper's table.
  int paper_dof = 0;
  /// The paper's time for 1000 samples [s] (SUN Ultra10) with convergent iteration and with
  /// resampling; equal for the Direct rows.
  double paper_seconds_converge = 0.0;
  double paper_seconds_resample = 0.0;
  /// True for the Hybrid rows of the table.
  bool hybrid = false;
  /// The parts (A, B) realising the example.
  std::shared_ptr<const ContactPair> pair;
  /// The CF identified at the seed, and the seed.
  ContactFormation cf;
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
};

/// The ten examples of Table 2, in the table's order.
/// @param data_dir the folder holding `models/paper/{cube,l_shape,bar}.obj`.
/// @throws InputError when a model cannot be loaded or a seed does not identify as the example's
///         CF type (which would mean the models changed).
std::vector<PaperExample> PaperTable2Examples(const std::string& data_dir);

}  // namespace cfplan
