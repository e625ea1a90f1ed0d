#include "supervised/task.h"

#include "core/check.h"

namespace tadell {

SupervisedTask SubsetRows(const SupervisedTask& task, const std::vector<int>& rows) {
  SupervisedTask out;
  out.id = task.id;
  out.name = task.name;
  out.descriptor = task.descriptor;
  out.x.resize(static_cast<Eigen::Index>(rows.size()), task.x.cols());
  out.y.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    TADELL_CHECK(rows[i] >= 0 && rows[i] < task.x.rows());
    out.x.row(static_cast<Eigen::Index>(i)) = task.x.row(rows[i]);
    out.y(static_cast<Eigen::Index>(i)) = task.y(rows[i]);
  }
  return out;
}

}  // namespace tadell
