#include "batch/batch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "batch/contact_sheet.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel.h"
#include "core/report.h"
#include "core/shell.h"

namespace relievo {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJobsFile = "batch-jobs.txt";
constexpr const char* kJobLog = "batch-joblog.tsv";
constexpr const char* kLogs = "batch-logs";
constexpr const char* kSummary = "batch-summary.json";
constexpr const char* kScript = "relievo-batch.sbatch";

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The last non-blank line of a text.
std::string last_line(const std::string& text) {
  size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return {};
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
}

// GNU parallel's job log: the last try of each sequence number (1-based line of the jobs file).
struct LoggedTry {
  int exit_code = 0;
  int signal = 0;
  double seconds = 0.0;
};

std::map<size_t, LoggedTry> read_job_log(const fs::path& path) {
  std::map<size_t, LoggedTry> tries;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; cells.size() < 8 && std::getline(row, cell, '\t');) cells.push_back(cell);
    if (cells.size() < 8) continue;
    try {
      tries[std::stoul(cells[0])] = {std::stoi(cells[6]), std::stoi(cells[7]), std::stod(cells[3])};
    } catch (const std::exception&) {
      continue;  // a line parallel did not finish writing
    }
  }
  return tries;
}

// Runs `jobs` (indices into all) under GNU parallel and fills their outcomes.
void run_parallel(const std::vector<BatchJob>& all, const std::vector<size_t>& jobs,
                  const BatchParams& params, BatchSummary* summary) {
  const fs::path parallel = find_program("parallel");
  if (parallel.empty())
    throw UsageError(
        "batch: GNU parallel is not installed (Debian package 'parallel'; tools/setup installs it)");
  const fs::path logs = params.folder / kLogs, joblog = params.folder / kJobLog;
  std::error_code ec;
  fs::remove_all(logs, ec);
  fs::remove(joblog, ec);
  ensure_directory(logs);
  const unsigned workers = params.workers ? params.workers : default_thread_count();
  std::string command =
      shell_quoted(parallel.string()) + " --will-cite --halt never -j " + std::to_string(workers) +
      " --retries " + std::to_string(std::max(1u, params.retries)) + " --joblog " +
      shell_quoted(joblog.string()) + " --results " + shell_quoted((logs / "job-{#}").string());
  for (const std::string& login : params.ssh_logins) command += " --sshlogin " + shell_quoted(login);
  command += " :::: " + shell_quoted((params.folder / kJobsFile).string()) + " > /dev/null 2> " +
             shell_quoted((params.folder / "batch-parallel.log").string());
  run_shell(command);
  const std::map<size_t, LoggedTry> tries = read_job_log(joblog);
  for (size_t k = 0; k < jobs.size(); ++k) {
    JobOutcome& outcome = summary->jobs[jobs[k]];
    const auto logged = tries.find(k + 1);
    const std::string err = last_line(text_of(logs / ("job-" + std::to_string(k + 1) + ".err")));
    if (logged == tries.end()) {
      outcome.state = JobState::failed;
      outcome.exit_code = -1;
      outcome.error = "never ran (see " + (params.folder / "batch-parallel.log").string() + ")";
      continue;
    }
    outcome.seconds = logged->second.seconds;
    outcome.exit_code = logged->second.exit_code;
    if (logged->second.exit_code == 0 && logged->second.signal == 0 &&
        job_complete(all[jobs[k]], params.manifest_folder)) {
      outcome.state = JobState::done;
    } else {
      outcome.state = JobState::failed;
      outcome.error =
          !err.empty()                    ? err
          : logged->second.signal != 0    ? "killed by signal " + std::to_string(logged->second.signal)
          : logged->second.exit_code == 0 ? "finished without a report.json"
                                          : "exit code " + std::to_string(logged->second.exit_code);
    }
  }
}

void submit_slurm(const BatchParams& params, BatchSummary* summary) {
  const fs::path sbatch = find_program("sbatch");
  if (params.dry_run) {
    summary->submit_message = "dry run: not submitted";
    return;
  }
  if (sbatch.empty()) {
    summary->submit_message = "sbatch is not on PATH: submit " + summary->script.string() + " on the cluster";
    return;
  }
  const fs::path answer = params.folder / "batch-sbatch.log";
  const int code = run_shell(shell_quoted(sbatch.string()) + " " + shell_quoted(summary->script.string()) +
                             " > " + shell_quoted(answer.string()) + " 2>&1");
  summary->submit_message = last_line(text_of(answer));
  if (code != 0) throw IoError(summary->script.string(), "sbatch failed: " + summary->submit_message);
  summary->submitted = true;
}

void write_sheet(const std::vector<BatchJob>& jobs, const BatchSummary& summary, const BatchParams& params) {
  std::vector<fs::path> pictures;
  for (size_t i = 0; i < jobs.size() && i < kMaxSheetJobs; ++i) {
    const JobState state = summary.jobs[i].state;
    const bool complete = state == JobState::done || state == JobState::skipped;
    pictures.push_back(complete ? job_picture(params.manifest_folder / jobs[i].out) : fs::path());
  }
  write_png(params.folder / "batch-sheet.png", contact_sheet(pictures));
}

const char* state_name(JobState state) {
  switch (state) {
    case JobState::done:
      return "done";
    case JobState::skipped:
      return "skipped";
    case JobState::failed:
      return "failed";
    case JobState::pending:
      return "pending";
  }
  return "?";
}

}  // namespace

bool job_complete(const BatchJob& job, const fs::path& manifest_folder) {
  const fs::path report = manifest_folder / job.out / "report.json";
  std::error_code ec;
  if (!fs::is_regular_file(report, ec)) return false;
  try {
    const nlohmann::json json = nlohmann::json::parse(text_of(report));
    return json.is_object() && json.value("model", std::string()) == job.model;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

std::string job_command(const BatchJob& job, const BatchParams& params) {
  std::string line("cd ");
  line.append(shell_quoted(params.manifest_folder.string()))
      .append(" && exec ")
      .append(shell_quoted(params.relievo.string()));
  for (const std::string* word : {&job.command, &job.model}) line.append(" ").append(shell_quoted(*word));
  for (const std::string& option : job.options) line.append(" ").append(shell_quoted(option));
  return line.append(" -o ").append(shell_quoted(job.out)).append(" --quiet");
}

SlurmLimits slurm_limits(const std::vector<BatchJob>& jobs) {
  double size = 1024.0;
  for (const BatchJob& job : jobs)
    for (size_t i = 0; i < job.options.size(); ++i) {
      std::string value;
      if (job.options[i] == "--size" && i + 1 < job.options.size()) value = job.options[i + 1];
      if (job.options[i].rfind("--size=", 0) == 0) value = job.options[i].substr(7);
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (!value.empty() && *end == '\0' && v > 0.0 && v <= 8192.0) size = std::max(size, v);
    }
  // A 1024² job peaks below 400 MiB and takes seconds; memory grows with the pixel count. Twice that, and
  // generous time, keep a slow node or a large model from being killed.
  const double pixels = (size / 1024.0) * (size / 1024.0);
  return {size_t(std::ceil(std::max(1024.0, 800.0 * pixels))),
          size_t(std::ceil(std::max(15.0, 5.0 * pixels)))};
}

std::string slurm_script(const std::vector<BatchJob>& jobs, const BatchParams& params) {
  const SlurmLimits limits = slurm_limits(jobs);
  const fs::path logs = params.folder / kLogs;
  std::string s = "#!/bin/bash\n";
  s += "# Relievo batch: " + std::to_string(jobs.size()) +
       " jobs, one per array index (index i runs line i + 1\n";
  s += "# of " + std::string(kJobsFile) + "). Submit with: sbatch " + kScript + "\n";
  s += "#SBATCH --job-name=relievo-batch\n";
  s += "#SBATCH --array=0-" + std::to_string(jobs.size() - 1) + "\n";
  s += "#SBATCH --cpus-per-task=2\n";
  s += "#SBATCH --mem=" + std::to_string(limits.memory_mb) + "M\n";
  char time[32];
  std::snprintf(time, sizeof time, "%zu:%02zu:00", limits.minutes / 60, limits.minutes % 60);
  s += "#SBATCH --time=" + std::string(time) + "\n";
  s += "#SBATCH --output=" + (logs / "slurm-%A_%a.out").string() + "\n";
  s += "#SBATCH --error=" + (logs / "slurm-%A_%a.err").string() + "\n";
  s += "set -eu\n";
  s += "export RELIEVO_THREADS=\"${SLURM_CPUS_PER_TASK:-2}\"\n";
  s += "case \"${SLURM_ARRAY_TASK_ID:?run this script with sbatch}\" in\n";
  for (size_t i = 0; i < jobs.size(); ++i)
    s += "  " + std::to_string(i) + ") " + job_command(jobs[i], params) + " ;;\n";
  s += "  *) echo \"relievo batch: no job for array index $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\n";
  s += "esac\n";
  return s;
}

BatchSummary run_batch(const std::vector<BatchJob>& jobs, const BatchParams& params) {
  Stopwatch clock;
  ensure_directory(params.folder);
  BatchSummary summary;
  summary.jobs.resize(jobs.size());
  std::vector<size_t> to_run;
  std::vector<BatchJob> pending;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (job_complete(jobs[i], params.manifest_folder)) {
      summary.jobs[i].state = JobState::skipped;
    } else {
      to_run.push_back(i);
      pending.push_back(jobs[i]);
    }
  }
  std::string lines;
  for (const BatchJob& job : pending) lines += job_command(job, params) + "\n";
  write_file_atomic(params.folder / kJobsFile, lines);
  if (params.runner == BatchRunner::slurm) {
    if (!pending.empty()) {
      summary.script = params.folder / kScript;
      write_file_atomic(summary.script, slurm_script(pending, params));
      fs::permissions(summary.script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
      submit_slurm(params, &summary);
    }
  } else if (!params.dry_run) {
    if (!to_run.empty()) run_parallel(jobs, to_run, params, &summary);
    if (params.sheet) write_sheet(jobs, summary, params);
  }
  for (const JobOutcome& o : summary.jobs) {
    summary.done += o.state == JobState::done;
    summary.skipped += o.state == JobState::skipped;
    summary.failed += o.state == JobState::failed;
    summary.pending += o.state == JobState::pending;
  }
  summary.wall_seconds = clock.elapsed_ms() / 1000.0;
  write_file_atomic(params.folder / kSummary, summary_json(jobs, summary));
  return summary;
}

std::string summary_json(const std::vector<BatchJob>& jobs, const BatchSummary& summary) {
  nlohmann::json results = nlohmann::json::array(), failures = nlohmann::json::array();
  for (size_t i = 0; i < jobs.size(); ++i) {
    const JobOutcome& o = summary.jobs[i];
    results.push_back(
        {{"row", jobs[i].row}, {"out", jobs[i].out}, {"state", state_name(o.state)}, {"seconds", o.seconds}});
    if (o.state == JobState::failed)
      failures.push_back(
          {{"row", jobs[i].row}, {"out", jobs[i].out}, {"exit_code", o.exit_code}, {"error", o.error}});
  }
  nlohmann::json json = {{"jobs", jobs.size()},        {"done", summary.done},
                         {"skipped", summary.skipped}, {"failed", summary.failed},
                         {"pending", summary.pending}, {"wall_seconds", summary.wall_seconds},
                         {"failures", failures},       {"results", results}};
  if (!summary.script.empty()) {
    json["slurm_script"] = summary.script.string();
    json["submitted"] = summary.submitted;
    json["submit_message"] = summary.submit_message;
  }
  return json.dump(2) + "\n";
}

}  // namespace relievo
