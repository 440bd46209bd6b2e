#pragma once
// The report page: report.html and its PNG pictures in one folder, from ReportData.
#include <string>
#include <vector>

#include "family/build_family.h"
#include "report/report_data.h"

namespace isoquad::report {

// What the page checks each instance against (the same targets the T-shape tests use): a
// quad whose scaled Jacobian is under `sj_min` has a corner sharper than asin(sj_min)
// (0.3: 17.5 degrees); `sj_mean` is the family-typical squareness; `distance_max` is the
// largest gap between the quads and the input, as a fraction of the input's bounding-box
// diagonal.
struct ReportTargets {
  double sj_min = 0.3, sj_mean = 0.9, distance_max = 0.005;
};

// What only the program that ran the build knows.
struct PageExtras {
  std::vector<StageTime> stages;  // after the quads folder's own (e.g. the ROM fit)
  double total_seconds = NAN;     // the whole command
  size_t peak_memory_bytes = 0;   // of the whole command (0: the build report's figure)
  std::string command;            // the command line, shown at the foot
};

struct PagePicture {
  std::string file;  // in the output folder
  int width = 0, height = 0;
};

// Writes `out_dir`/report.html and its pictures (the folder is created; files of an earlier
// report there are replaced, each complete or absent); returns the pictures written.
// Throws std::runtime_error naming the file that cannot be written.
std::vector<PagePicture> writeReportPage(const ReportData& data, const std::string& out_dir,
                                         const PageExtras& extras = {}, const ReportTargets& targets = {});

}  // namespace isoquad::report
