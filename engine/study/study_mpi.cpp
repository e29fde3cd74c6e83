#include "study/study_mpi.h"

#include "common/errors.h"

#ifndef BLABERUS_WITH_MPI

namespace blaberus::study {
int run_study_mpi(const std::filesystem::path&, const StudyOptions&) {
  throw InputError(SourceLoc{"--mpi", 0, 0}, "", "this blaberus was built without MPI", "install libopenmpi-dev and configure again (BLABERUS_MPI=ON)");
}
}  // namespace blaberus::study

#else

#include <fmt/format.h>
#include <mpi.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <deque>
#include <iostream>
#include <thread>

namespace blaberus::study {
namespace {

constexpr int kTagReport = 1;  // worker -> 0: {finished index or -1, exit code}
constexpr int kTagWork = 2;    // 0 -> worker: next index, or -1 to stop

bool stopped(const StudyOptions& o) { return o.stop && *o.stop; }

// Runs one variant as a child process; SIGTERM reaches it when the rank is told to stop.
int run_child(const StudyPlan& plan, const StudyLayout& layout, int index, const StudyOptions& o) {
  const auto& v = plan.variants[static_cast<std::size_t>(index)];
  const pid_t pid = start_variant(plan, v, layout);
  bool killed = false;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (stopped(o) && !killed) killed = kill(pid, SIGTERM) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const int code = exit_code_of(status);
  write_exit_code(layout, v, code);
  return code;
}

void work(const StudyPlan& plan, const StudyLayout& layout, const StudyOptions& o) {
  int report[2] = {-1, 0};
  for (;;) {
    MPI_Send(report, 2, MPI_INT, 0, kTagReport, MPI_COMM_WORLD);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    report[0] = index;
    report[1] = run_child(plan, layout, index, o);
  }
}

void coordinate(const StudyPlan& plan, const StudyLayout& layout, const std::vector<int>& to_run, int ranks, const StudyOptions& o) {
  std::deque<int> queue(to_run.begin(), to_run.end());
  int workers = ranks - 1, finished = 0;
  pid_t own = 0;
  int own_index = -1;
  bool killed = false;
  auto progress = [&] {
    if (!o.quiet) fmt::print(stderr, "study {} (MPI, {} ranks): {}/{} finished, {} waiting\n", plan.name, ranks, finished, to_run.size(), queue.size());
  };
  for (;;) {
    const bool stopping = stopped(o);
    if (!own && !queue.empty() && !stopping) {
      own_index = queue.front();
      queue.pop_front();
      own = start_variant(plan, plan.variants[static_cast<std::size_t>(own_index)], layout);
      killed = false;
    }
    if (own) {
      if (stopping && !killed) killed = kill(own, SIGTERM) == 0;
      int status = 0;
      if (waitpid(own, &status, WNOHANG) == own) {
        write_exit_code(layout, plan.variants[static_cast<std::size_t>(own_index)], exit_code_of(status));
        own = 0;
        ++finished;
        progress();
      }
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagReport, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int report[2];
      MPI_Recv(report, 2, MPI_INT, st.MPI_SOURCE, kTagReport, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (report[0] >= 0) {
        ++finished;
        progress();
      }
      int next = -1;
      if (!queue.empty() && !stopping) {
        next = queue.front();
        queue.pop_front();
      }
      MPI_Send(&next, 1, MPI_INT, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
      if (next < 0) --workers;
      continue;
    }
    if ((queue.empty() || stopping) && !own && workers == 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

struct MpiSession {
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
};

}  // namespace

int run_study_mpi(const std::filesystem::path& file, const StudyOptions& options) {
  MpiSession session;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  StudyOptions o = options;
  o.quiet = o.quiet || rank != 0;
  StudyPlan plan;
  PreparedStudy prepared;
  std::string dir;
  int ok = 1;
  if (rank == 0) {
    try {
      plan = checked_study(file, o.yes, o.tweaks);
      prepared = prepare_study_folder(plan, o);
      dir = prepared.layout.dir.string();
      if (!o.quiet) fmt::print("study {} (MPI, {} ranks): {} ({} of {} variants to run)\n", plan.name, ranks, dir, prepared.to_run.size(), plan.variants.size());
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      ok = 0;
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (!ok) return 2;  // rank 0 said why
  if (rank != 0) plan = load_study(file, o.tweaks);
  int len = static_cast<int>(dir.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
  dir.resize(static_cast<std::size_t>(len));
  MPI_Bcast(dir.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
  const StudyLayout layout{dir};
  if (rank == 0) coordinate(plan, layout, prepared.to_run, ranks, o);
  else work(plan, layout, o);
  MPI_Barrier(MPI_COMM_WORLD);
  int code = 0;
  if (rank == 0) {
    code = finish_study(plan, prepared, stopped(o));
    if (!o.quiet) fmt::print("{}: {}/summary.md\n", stopped(o) ? "interrupted" : code == 0 ? "complete" : "failed", dir);
  }
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return code;
}

}  // namespace blaberus::study

#endif
