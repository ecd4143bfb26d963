#include "sph/server/worker.hpp"

#include <signal.h>
#include <unistd.h>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <thread>

#include "sph/server/job_runner.hpp"
#include "sph/server/worker_files.hpp"
#include "sph/v1/worker.pb.h"

namespace sph::server {

int run_worker(const std::filesystem::path& job_dir) {
  v1::WorkerTask task;
  if (!read_message_file(job_dir / kTaskFile, task)) {
    std::fprintf(stderr, "sphd --worker: %s is missing or is not a task sphd wrote\n", (job_dir / kTaskFile).c_str());
    return 2;
  }
  // The stop signals are taken by one thread, which asks the run to stop; the run checkpoints.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGUSR2);  // sent to itself once the run has ended
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  JobControl control;
  std::thread stopper([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    if (sig == SIGUSR2) return;  // the run ended: nothing to stop
    control.shutdown = true;
    control.stop = true;
  });

  auto out = std::make_shared<spdlog::sinks::stdout_sink_mt>();  // Slurm's slurm-JOBID.out
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((job_dir / "job.log").string());
  out->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] %v");
  file->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] %v");
  auto log = std::make_shared<spdlog::logger>("job " + task.job().id(), spdlog::sinks_init_list{out, file});
  log->flush_on(spdlog::level::info);

  StoredJob job;
  job.job = task.job();
  job.spec = task.spec();
  JobPlacement where;
  where.device = task.cuda() ? DeviceChoice::kCuda : DeviceChoice::kCpu;
  where.cuda_device = 0;
  where.threads = std::max(1, task.threads());
  RunnerSettings rs{job_dir, task.checkpoint_interval_s(), task.progress_interval_s(), task.max_run_time_s()};
  char host[256] = "";
  (void)::gethostname(host, sizeof host - 1);
  const char* slurm_id = std::getenv("SLURM_JOB_ID");
  log->info("worker on {}{} for job {}", host, slurm_id ? std::string(" (Slurm job ") + slurm_id + ")" : "", task.job().id());

  v1::WorkerOutcome outcome;
  try {
    WorkerEventWriter events(job_dir);
    events.append(log_event("info", std::string("worker started on ") + host +
                                        (slurm_id ? std::string(" as Slurm job ") + slurm_id : std::string())));
    const JobOutcome o = run_job(job, where, rs, events, control, log, nullptr);
    switch (o.end) {
      case JobEnd::kCompleted: outcome.set_end(v1::WorkerOutcome::END_COMPLETED); break;
      case JobEnd::kFailed: outcome.set_end(v1::WorkerOutcome::END_FAILED); break;
      case JobEnd::kCancelled:
      case JobEnd::kInterrupted: outcome.set_end(v1::WorkerOutcome::END_STOPPED); break;
    }
    *outcome.mutable_result() = o.result;
    for (const auto& f : o.files) outcome.add_files(f);
  } catch (const std::exception& e) {
    const JobOutcome o = engine_failure(e.what());
    outcome.set_end(v1::WorkerOutcome::END_FAILED);
    *outcome.mutable_result() = o.result;
    log->error("the worker failed: {}", e.what());
  }
  int status = 0;
  try {
    write_message_file(job_dir / kOutcomeFile, outcome);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    status = 3;
  }
  ::kill(::getpid(), SIGUSR2);  // wakes the stopper thread (blocked below) so it can be joined
  stopper.join();
  return status;
}

}  // namespace sph::server
