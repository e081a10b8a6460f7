// report.html: one self-contained page (inline SVG and CSS, no script, no external file)
// with the run's stage report and its plots (plots.hpp). Like the task module, the
// report reads the run only through the public C calls.
#pragma once

#include <string>

#include "task/task_result.hpp"

namespace dp::report {

// The page. Never throws for a plot that cannot be drawn: the plot's place then says
// why (the stage that did not run, or the plot's error).
std::string report_html(const task::TaskResult &result);

// Writes report_html to file. Throws dp::Error IO naming the file and the reason.
void write_report(const task::TaskResult &result, const std::string &file);

}  // namespace dp::report
