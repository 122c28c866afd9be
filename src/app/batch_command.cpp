// relievo batch MANIFEST [-j N] [--runner parallel|slurm] [--retries N] [--sshlogin HOST]... [--dry-run]
//               [-o DIR] [--quiet]
// runs the jobs of a manifest (CSV `model,command,options,out` or the same as a JSON array; see
// batch/manifest.h) as independent relievo processes under GNU parallel, or writes (and submits) a Slurm
// job array. Complete jobs are skipped. Exit 0 when every job is done or skipped, 3 when any failed.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/commands.h"
#include "batch/batch.h"
#include "batch/manifest.h"
#include "core/error.h"

namespace relievo {

namespace {

struct BatchOptions {
  std::string manifest;
  std::string output;
  std::string runner = "parallel";
  unsigned workers = 0;
  unsigned retries = 1;
  std::vector<std::string> ssh_logins;
  bool dry_run = false;
  bool no_sheet = false;
  CommonOptions common;
};

// The commands a job may run: every subcommand that reads a model and writes a folder with report.json.
void check_commands(const CLI::App& app, const std::vector<BatchJob>& jobs, const std::string& manifest) {
  static const std::set<std::string> kNotJobs = {"batch", "styles", "paint", "palette"};
  for (const BatchJob& job : jobs) {
    const auto named = app.get_subcommands([&](const CLI::App* c) { return c->get_name() == job.command; });
    const bool known = !named.empty();
    if (!known || kNotJobs.count(job.command))
      throw InputError(manifest + ":" + std::to_string(job.row),
                       "'" + job.command + "' is not a relievo command a batch job can run");
  }
}

std::filesystem::path this_program() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw IoError("/proc/self/exe", "cannot find the relievo program: " + ec.message());
  return self;
}

void print_summary(const std::vector<BatchJob>& jobs, const BatchSummary& s, const BatchParams& params) {
  std::printf("batch: %zu jobs: %zu done, %zu skipped, %zu failed", jobs.size(), s.done, s.skipped, s.failed);
  if (s.pending) std::printf(", %zu %s", s.pending, params.runner == BatchRunner::slurm ? "in the array" : "not run");
  std::printf(" (%.1f s)\n", s.wall_seconds);
  for (size_t i = 0; i < jobs.size(); ++i)
    if (s.jobs[i].state == JobState::failed)
      std::printf("  failed: row %zu (%s): %s\n", jobs[i].row, jobs[i].out.c_str(), s.jobs[i].error.c_str());
  if (!s.script.empty()) std::printf("slurm: %s (%s)\n", s.script.c_str(), s.submit_message.c_str());
  std::printf("wrote %s\n", (params.folder / "batch-summary.json").c_str());
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto o = std::make_shared<BatchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Run a manifest of jobs (CSV model,command,options,out or JSON) under GNU parallel or Slurm");
  cmd->add_option("manifest", o->manifest, "The manifest (.csv, or .json: an array of jobs)")->required();
  cmd->add_option("-o,--output", o->output, "Batch folder for job list, logs, summary, Slurm script (default: "
                                            "the manifest's folder)");
  cmd->add_option("--runner", o->runner, "parallel (GNU parallel, default) or slurm (a job-array script)")
      ->check(CLI::IsMember({"parallel", "slurm"}));
  cmd->add_option("-j,--jobs", o->workers, "Jobs at once per host (parallel -j); 0 = one per core")
      ->check(CLI::Range(0u, 1024u));
  cmd->add_option("--retries", o->retries, "Tries per job before it counts as failed")->check(CLI::Range(1u, 100u));
  cmd->add_option("--sshlogin", o->ssh_logins,
                  "Run jobs on this host too (parallel --sshlogin; ':' is this machine; same paths everywhere)");
  cmd->add_flag("--dry-run", o->dry_run, "Write the job list (and Slurm script), run and submit nothing");
  cmd->add_flag("--no-sheet", o->no_sheet, "Do not write batch-sheet.png (the contact sheet of the jobs' pictures)");
  add_common_options(cmd, &o->common);
  cmd->callback([o, &app] {
    const std::filesystem::path manifest = o->manifest;
    const std::vector<BatchJob> jobs = read_manifest(manifest);
    check_commands(app, jobs, o->manifest);
    BatchParams params;
    params.runner = o->runner == "slurm" ? BatchRunner::slurm : BatchRunner::parallel;
    params.workers = o->workers;
    params.retries = o->retries;
    params.ssh_logins = o->ssh_logins;
    params.dry_run = o->dry_run;
    params.sheet = !o->no_sheet;
    params.manifest_folder = std::filesystem::absolute(manifest).parent_path();
    params.folder = o->output.empty() ? params.manifest_folder : std::filesystem::absolute(o->output);
    params.relievo = this_program();
    const BatchSummary summary = run_batch(jobs, params);
    if (!o->common.quiet) print_summary(jobs, summary, params);
    if (summary.failed)
      throw Error("batch: " + std::to_string(summary.failed) + " of " + std::to_string(jobs.size()) +
                  " jobs failed (see " + (params.folder / "batch-summary.json").string() + ")");
  });
}

}  // namespace relievo
