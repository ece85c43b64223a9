#pragma once

#include <string>
#include <utility>
#include <vector>

#include "batch/batch_manifest.h"

namespace isoemp {

// One row of summary.csv and index.html. Numbers are text, "" where unknown.
struct BatchRow {
  int job = 0;
  std::string folder;               // the job's name: its folder under the batch's output
  std::vector<std::string> values;  // per varied key
  std::string status;               // ok | failed | skipped | missing
  std::string error;
  std::string initial_total, result_total;
  std::vector<std::pair<std::string, std::string>> terms;  // the result's cost terms
  std::string mean_ik_error_m, max_ik_error_m;
  std::string executable;  // "true" / "false" once results carry limits
  std::string duration_s;  // the delivered timing's duration, once results carry "timing"
  std::string seconds;
  bool picture = false;  // the folder holds final.png
};

// The row of `job` from its folder under `out` (batch_job.json, summary.json): the result's
// breakdown from summary.json's "result" when present, else "final"; executable from
// "limits"."executable" and duration_s from "timing"."duration_s" when present.
BatchRow job_row(const std::string& out, const BatchJob& job, const std::string& status);
// A row for a job that has no result.
BatchRow job_row_without_result(const BatchJob& job, const std::string& status,
                                const std::string& error, double seconds);

// summary.csv: job, one column per varied key, status, error, initial_total, result_total,
// each term of the result, mean_ik_error_m, max_ik_error_m, executable, duration_s, seconds,
// folder. Numbers in full (10 significant digits).
std::string summary_csv(const BatchManifest& manifest, const std::vector<BatchRow>& rows);
// A static page with the same table for a person: each row's thumbnail (final.png, linked to
// its folder), then executable, result_total and duration_s, then the other columns (error
// last); measured numbers shown to 4 significant digits with the full value as the cell's
// tooltip (title); sortable by any column (by the full values); the header stays in view
// while scrolling. Opens from disk; no server.
std::string index_html(const BatchManifest& manifest, const std::vector<BatchRow>& rows);

// A CSV text as rows of cells (quotes as summary_csv writes them). Throws Error naming
// `where` for an unclosed quote.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& where);

}  // namespace isoemp
