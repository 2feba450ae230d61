// `hero campaign`: expand a campaign file into explore runs, run them as child processes of this
// same binary (each run is exactly the command line commands.txt holds), and report. The process
// pool, the signals and the wall clock live here; the expansion, the draws and the report are the
// pure apps/campaign library.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "apps/campaign/campaign_plan.hpp"
#include "apps/campaign/campaign_report.hpp"
#include "apps/campaign/run_outcome.hpp"
#include "apps/hero/arguments.hpp"
#include "apps/hero/commands.hpp"

extern char** environ;

namespace hero::app {
namespace {

namespace fs = std::filesystem;
using campaign::CampaignPlan;

constexpr const char* kUsage =
    "usage: hero campaign CAMPAIGN.yaml --out DIR [-j N] [--quiet]\n"
    "       hero campaign plan CAMPAIGN.yaml --out DIR\n"
    "       hero campaign report DIR\n";

std::string heroBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw campaign::CampaignError("cannot resolve /proc/self/exe: " + ec.message());
  return self.string();
}

CampaignPlan makePlan(const std::string& campaign_file, const std::string& out) {
  const campaign::CampaignSpec spec = campaign::loadCampaign(campaign_file);
  std::vector<campaign::MissionInfo> missions;
  for (const std::string& m : spec.missions) missions.push_back(campaign::describeMission(m));
  CampaignPlan plan = campaign::expandCampaign(spec, missions, out, heroBinary());
  campaign::writePlan(plan);
  return plan;
}

std::string clock(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}

bool crashedIn(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "summary.json");
  if (!in) return false;
  try {
    return nlohmann::json::parse(in).value("crashed", false);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

// Starts one run: stdout and stderr to RUNDIR/explore.log, the default signal mask and actions.
pid_t spawnRun(const CampaignPlan& plan, const campaign::PlannedRun& run) {
  std::vector<std::string> argv = campaign::runArgv(plan, run);
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const std::string log = (fs::path(run.run_dir) / "explore.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  // The same binary, whatever PATH says: /proc/self/exe (argv[0] names it for messages).
  const int err = posix_spawn(&pid, "/proc/self/exe", &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (err != 0) {
    throw campaign::CampaignError("cannot start run " + run.id + ": " + std::strerror(err));
  }
  return pid;
}

struct Progress {
  std::size_t total = 0, done = 0, reused = 0, crashed = 0, failed = 0;
  double made_wall_s = 0.0;  // summed wall time of the runs this invocation finished
  std::size_t made = 0;
};

void printProgress(const Progress& p, std::size_t running, int jobs, double elapsed_s) {
  const std::size_t left = p.total - p.done - p.failed;
  double eta = NAN;
  if (p.made > 0) {
    const double per_run = p.made_wall_s / static_cast<double>(p.made);
    const double lanes = static_cast<double>(
        std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs), left)));
    eta = per_run * static_cast<double>(left) / lanes;
  }
  std::fprintf(stderr,
               "\rhero campaign: %zu/%zu runs done, %zu crashed, %zu failed, %zu running, %s "
               "elapsed, ETA %s   ",
               p.done, p.total, p.crashed, p.failed, running, clock(elapsed_s).c_str(),
               left == 0 ? "0m00s" : clock(eta).c_str());
}

int runCampaign(const std::string& campaign_file, const std::string& out, int jobs, bool quiet) {
  const CampaignPlan plan = makePlan(campaign_file, out);
  Progress p;
  p.total = plan.runs.size();
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (campaign::runFinished(plan.runs[i].run_dir)) {
      ++p.done;
      ++p.reused;
      p.crashed += crashedIn(plan.runs[i].run_dir) ? 1 : 0;
    } else {
      queue.push_back(i);
    }
  }
  if (!quiet) {
    std::fprintf(stderr, "hero campaign: %zu runs planned in %s (%zu finished before, kept)\n",
                 p.total, plan.out_dir.c_str(), p.reused);
  }

  // SIGINT and SIGTERM are taken synchronously (sigtimedwait), so a signal cannot fall between a
  // check and a wait; the children start with the default mask.
  sigset_t set, old;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCHLD);
  sigprocmask(SIG_BLOCK, &set, &old);

  const auto wall_start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  struct Child {
    std::size_t run;
    std::chrono::steady_clock::time_point started;
  };
  std::map<pid_t, Child> children;
  int stop_signal = 0;
  std::vector<std::string> failures;

  auto reap = [&](bool block) {
    for (;;) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, block ? 0 : WNOHANG);
      if (pid <= 0) return;
      const auto it = children.find(pid);
      if (it == children.end()) continue;
      const campaign::PlannedRun& run = plan.runs[it->second.run];
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.started)
              .count();
      children.erase(it);
      if (campaign::runFinished(run.run_dir)) {
        ++p.done;
        ++p.made;
        p.made_wall_s += wall_s;
        p.crashed += crashedIn(run.run_dir) ? 1 : 0;
      } else if (stop_signal == 0) {
        ++p.failed;
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        failures.push_back(run.id + " (exit " + std::to_string(code) + ", see " + run.run_dir +
                           "/explore.log)");
      }
      if (block && children.empty()) return;
    }
  };

  try {
    while (stop_signal == 0 && (!queue.empty() || !children.empty())) {
      while (!queue.empty() && children.size() < static_cast<std::size_t>(jobs)) {
        const std::size_t i = queue.front();
        queue.pop_front();
        children[spawnRun(plan, plan.runs[i])] = {i, std::chrono::steady_clock::now()};
      }
      if (!quiet) printProgress(p, children.size(), jobs, elapsed());
      const timespec tick{0, 500'000'000};
      siginfo_t info;
      const int sig = sigtimedwait(&set, &info, &tick);
      if (sig == SIGINT || sig == SIGTERM) {
        stop_signal = sig;
        for (const auto& [pid, child] : children) kill(pid, sig);
      }
      reap(false);
    }
  } catch (...) {
    for (const auto& [pid, child] : children) kill(pid, SIGTERM);
    reap(true);
    sigprocmask(SIG_SETMASK, &old, nullptr);
    throw;
  }
  if (!children.empty()) reap(true);
  sigprocmask(SIG_SETMASK, &old, nullptr);
  if (!quiet) {
    printProgress(p, 0, jobs, elapsed());
    std::fputs("\n", stderr);
  }

  campaign::writeWallTime(plan.out_dir,
                          {elapsed(), jobs, static_cast<int>(p.made), stop_signal != 0});
  const std::size_t finished = campaign::writeCampaignReport(plan.out_dir);
  for (const std::string& f : failures) {
    std::fprintf(stderr, "hero campaign: run could not be made: %s\n", f.c_str());
  }
  if (stop_signal != 0) {
    std::fprintf(stderr,
                 "hero campaign: stopped by %s: the report in %s covers the %zu finished runs of "
                 "%zu (incomplete)\n",
                 stop_signal == SIGINT ? "SIGINT" : "SIGTERM", plan.out_dir.c_str(), finished,
                 p.total);
    return 128 + stop_signal;
  }
  if (!quiet) {
    std::printf(
        "%s: %zu runs (%zu made in %.1f s with -j %d, %zu kept), %zu crashed; wrote "
        "%s/{campaign.json,campaign.md}\n",
        plan.spec.name.c_str(), p.total, p.made, elapsed(), jobs, p.reused, p.crashed,
        plan.out_dir.c_str());
  }
  return failures.empty() ? 0 : 1;
}

}  // namespace

int campaignCommand(const std::vector<std::string>& args) {
  const std::string mode = args.empty() ? "" : args[0];
  if (mode == "report") {
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    const Arguments parsed("campaign report", rest, {}, {});
    if (!parsed.ok() || !parsed.positional()) {
      std::fprintf(stderr, "%s%s", parsed.ok() ? "" : (parsed.error() + "\n").c_str(), kUsage);
      return 2;
    }
    const std::size_t n = campaign::writeCampaignReport(*parsed.positional());
    std::printf("%zu finished runs reported in %s/{campaign.json,campaign.md}\n", n,
                parsed.positional()->c_str());
    return 0;
  }
  const bool plan_only = mode == "plan";
  const std::vector<std::string> rest(args.begin() + (plan_only ? 1 : 0), args.end());
  Arguments parsed(
      plan_only ? "campaign plan" : "campaign", rest,
      plan_only ? std::set<std::string>{"--out"} : std::set<std::string>{"--out", "-j"},
      plan_only ? std::set<std::string>{} : std::set<std::string>{"--quiet"});
  int jobs = 1;
  if (!plan_only && parsed.value("-j")) {
    const std::optional<double> j = parsed.number("-j");
    if (parsed.ok() && (!j || *j < 1 || *j > 256 || *j != std::floor(*j))) {
      std::fprintf(stderr, "hero campaign: -j must be a whole number from 1 to 256\n");
      return 2;
    }
    if (j) jobs = static_cast<int>(*j);
  }
  if (!parsed.ok() || !parsed.positional() || !parsed.value("--out")) {
    std::fprintf(stderr, "%s%s", parsed.ok() ? "" : (parsed.error() + "\n").c_str(), kUsage);
    return 2;
  }
  if (plan_only) {
    const CampaignPlan plan = makePlan(*parsed.positional(), *parsed.value("--out"));
    std::printf("%zu runs planned: %s/{plan.json,commands.txt,runs/*/mission.yaml}\n",
                plan.runs.size(), plan.out_dir.c_str());
    return 0;
  }
  return runCampaign(*parsed.positional(), *parsed.value("--out"), jobs, parsed.has("--quiet"));
}

}  // namespace hero::app
