// relievo batch: runs a manifest's jobs (see batch/manifest.h) as independent relievo processes on an
// existing engine — GNU parallel on this machine or over ssh, or a Slurm job array — without a
// scheduler of its own.
//
// Every job runs in the manifest's folder as `relievo COMMAND MODEL OPTIONS... -o OUT --quiet`. A job is
// complete when its output folder holds a report.json that names its model: relievo publishes a job's
// products together, so a report means the whole job. Complete jobs are skipped, which makes a batch
// resumable; remove a job's folder to run it again.
//
// The batch folder (BatchParams::folder) receives:
//   batch-jobs.txt        the shell command of each job that runs (one per line)
//   batch-joblog.tsv      GNU parallel's job log (exit code, run time and host of every try)
//   batch-logs/job-N.err  what job N (the Nth line of batch-jobs.txt) printed on stderr
//   batch-summary.json    jobs done, skipped and failed (each failure with its error line), wall time
//   batch-sheet.png       the contact sheet: each job's picture in manifest order (the first
//                         kMaxSheetJobs jobs; runner parallel)
//   relievo-batch.sbatch  the Slurm array script (runner slurm)
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "batch/manifest.h"

namespace relievo {

enum class BatchRunner { parallel, slurm };

struct BatchParams {
  BatchRunner runner = BatchRunner::parallel;
  unsigned workers = 0;                   ///< parallel -j; 0 = one per core
  unsigned retries = 1;                   ///< tries per job (parallel --retries)
  std::vector<std::string> ssh_logins;    ///< parallel --sshlogin (":" is this machine); shared paths assumed
  bool dry_run = false;                   ///< write the scripts, run nothing
  std::filesystem::path folder;           ///< the batch folder (created)
  std::filesystem::path manifest_folder;  ///< where the jobs run (relative paths resolve here)
  std::filesystem::path relievo;          ///< the relievo program the jobs run
  bool sheet = true;                      ///< write batch-sheet.png after a parallel run
};

/// The contact sheet shows at most this many jobs (the first ones).
inline constexpr size_t kMaxSheetJobs = 256;

enum class JobState { done, skipped, failed, pending };

struct JobOutcome {
  JobState state = JobState::pending;
  int exit_code = 0;  ///< of the last try (failed jobs)
  std::string error;  ///< the job's last stderr line (failed jobs)
  double seconds = 0.0;
};

struct BatchSummary {
  std::vector<JobOutcome> jobs;  ///< per manifest job, in manifest order
  size_t done = 0, skipped = 0, failed = 0, pending = 0;
  double wall_seconds = 0.0;
  std::filesystem::path script;  ///< the Slurm script (runner slurm)
  bool submitted = false;        ///< the Slurm script went to sbatch
  std::string submit_message;    ///< sbatch's answer, or why it was not submitted
};

/// Whether a job's output folder holds a complete result (a report.json whose "model" is the job's).
bool job_complete(const BatchJob& job, const std::filesystem::path& manifest_folder);

/// The shell command that runs one job (every word quoted for /bin/sh).
std::string job_command(const BatchJob& job, const BatchParams& params);

/// Memory (MiB) and time (minutes) one job is granted in a Slurm array: estimated from the largest
/// canvas (`--size`, default 1024) among the jobs, with a safety factor.
struct SlurmLimits {
  size_t memory_mb = 0;
  size_t minutes = 0;
};
SlurmLimits slurm_limits(const std::vector<BatchJob>& jobs);

/// The Slurm array script: one array index per job in `jobs` (index i runs jobs[i]).
std::string slurm_script(const std::vector<BatchJob>& jobs, const BatchParams& params);

/// Runs the batch. Complete jobs are skipped; the others run under the chosen runner.
/// @throws IoError when the batch folder cannot be written; UsageError when GNU parallel is missing.
BatchSummary run_batch(const std::vector<BatchJob>& jobs, const BatchParams& params);

/// The summary as JSON (what batch-summary.json holds).
std::string summary_json(const std::vector<BatchJob>& jobs, const BatchSummary& summary);

}  // namespace relievo
