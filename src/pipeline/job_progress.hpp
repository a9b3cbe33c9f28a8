// One progress figure for a whole render() job, which runs several renders (the pen estimate,
// the coarse passes, the full-size ones, a final tour): each piece of work is announced with its
// expected cost before it runs, and its stages' own fractions are mapped into it. The figure
// never decreases.
#pragma once

#include <string>

#include "scribble/progress.hpp"

namespace scribble::detail {

class JobProgress {
 public:
  explicit JobProgress(ProgressCallback callback) : callback_(std::move(callback)) {}

  // Work of this cost is planned (it adds to the total the job fraction is measured against;
  // a negative cost corrects an earlier plan).
  void expect(double cost) { planned_ += cost; }
  // A piece of work of `cost` on `points` points begins. Its stippling takes `first_share` of
  // it, the stages after it (connect, tour) the rest. (The density division reports no
  // progress of its own: its pieces show as they end.)
  void begin(double cost, int points, double first_share);
  // The callback for the stages: their names get `tail` appended ("stipple" + " coarse 2/3"),
  // and the job fraction and point count are filled in. Empty when the job has no callback.
  ProgressCallback stages(std::string tail);

 private:
  bool report(const Progress& p, const std::string& tail);

  ProgressCallback callback_;
  double planned_ = 0.0;  // total cost planned
  double done_ = 0.0;     // cost of the pieces finished
  double cost_ = 0.0;     // the current piece
  double first_share_ = 1.0;
  double shown_ = 0.0;  // the job fraction last reported; it never decreases
  int points_ = 0;
};

}  // namespace scribble::detail
