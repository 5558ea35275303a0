#include "sweep_emit.hpp"

#include <cctype>
#include <filesystem>

#include "skyweave/core/settings.hpp"

namespace skyweave::apps {
namespace {

std::string task_command(const std::string& bin, const std::string& dir, const std::string& index) {
  return shell_quote(bin) + " sweep --task " + shell_quote(dir) + " " + index;
}

// a Slurm job name: the scenario file's stem, readable characters only
std::string job_name(const SweepPlan& plan) {
  std::string name = "skyweave-sweep-";
  for (const char c : std::filesystem::path(plan.scenario).stem().string())
    name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return name;
}

}  // namespace

std::string shell_quote(const std::string& text) {
  const bool safe = !text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                            "0123456789_./:=+-@,") == std::string::npos;
  if (safe) return text;
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string parallel_command_list(const SweepPlan& plan, const std::string& bin, const std::string& dir) {
  std::string out;
  for (const auto& run : plan.runs) out += task_command(bin, dir, std::to_string(run.index)) + "\n";
  return out;
}

void check_slurm_path(const std::string& dir) {
  if (shell_quote(dir) != dir)
    throw ConfigError("--out " + dir + ": Slurm's #SBATCH lines cannot quote, so for --emit slurm the sweep "
                      "folder's path must be made of letters, digits and _ . / : = + - @ , only");
}

std::string slurm_script(const SweepPlan& plan, const std::string& bin, const std::string& dir,
                         std::optional<unsigned> max_running) {
  const std::string logs = dir + "/" + kSlurmLogFolder;
  const std::string name = job_name(plan);
  std::string array = "0-" + std::to_string(plan.runs.size() - 1);
  if (max_running) array.append("%").append(std::to_string(*max_running));
  const std::string merge = "exec " + shell_quote(bin) + " sweep --merge " + shell_quote(dir);
  std::string s;
  s += "#!/bin/bash\n";
  s += "# skyweave sweep of " + plan.scenario + ": " + std::to_string(plan.runs.size()) +
       " runs as one Slurm job array, then a merge into sweep.csv.\n";
  s += "# On a login node:  bash " + dir + "/" + kSlurmScriptName + " [sbatch options, e.g. --partition=NAME]\n";
  s += "#   submits this script as the array and a merge job that starts when every task has ended\n";
  s += "#   (--dependency=afterany). `sbatch` on this file submits the array alone; merge later with:\n";
  s += "#   " + merge.substr(5) + "\n";
  s += "# Every node must see the sweep folder and the skyweave binary at these paths (a shared file system).\n";
  s += "#SBATCH --job-name=" + name + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += "#SBATCH --ntasks=1\n";
  if (plan.options.threads != "auto") s += "#SBATCH --cpus-per-task=" + plan.options.threads + "\n";
  s += "#SBATCH --output=" + logs + "/task-%A_%a.out\n";
  s += "set -euo pipefail\n";
  s += "if [ -n \"${SLURM_ARRAY_TASK_ID:-}\" ]; then\n";
  s += "  exec " + task_command(bin, dir, "\"$SLURM_ARRAY_TASK_ID\"") + "\n";
  s += "fi\n";
  s += "array=$(sbatch --parsable \"$@\" \"$0\")\n";
  s += "array=${array%%;*}  # --parsable prints JOBID or JOBID;CLUSTER\n";
  s += "merge=$(sbatch --parsable \"$@\" --dependency=afterany:\"$array\" --job-name=" + name +
       "-merge --output=" + logs + "/merge-%j.out --wrap=" + shell_quote(merge) + ")\n";
  s += "echo \"skyweave sweep: job array $array (" + std::to_string(plan.runs.size()) +
       " tasks), merge job ${merge%%;*}; sweep.csv will be in " + dir + "\"\n";
  return s;
}

}  // namespace skyweave::apps
