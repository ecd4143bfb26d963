#pragma once
// A real sphd for a test: started as a child process on 127.0.0.1 with its own data folder,
// stopped with SIGTERM (or killed with SIGKILL) and started again on the same port.
#include <grpcpp/grpcpp.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sph/v1/service.grpc.pb.h"

namespace sph::test {

inline int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

class DaemonProcess {
 public:
  // `address_space`: bytes of virtual memory the daemon may map (RLIMIT_AS); 0: no limit. A
  // test of hostile requests sets it, so that an unbounded allocation fails that test instead
  // of taking the machine.
  DaemonProcess(std::filesystem::path dir, std::vector<std::string> extra_args, rlim_t address_space = 0)
      : dir_(std::move(dir)), extra_(std::move(extra_args)), port_(free_port()), address_space_(address_space) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    start();
  }
  ~DaemonProcess() {
    if (pid_ > 0) stop();
  }

  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path job_dir(const std::string& id) const { return dir_ / "data" / "jobs" / id; }

  void start() {
    const auto port_file = dir_ / "port";
    std::filesystem::remove(port_file);
    std::vector<std::string> args = {SPHD_PATH, "--listen", address(), "--data-dir", (dir_ / "data").string(),
                                     "--port-file", port_file.string()};
    // No HTTP gateway unless the test asks for one: its default port would be shared by every
    // daemon the tests start at once.
    if (std::find(extra_.begin(), extra_.end(), "--http-listen") == extra_.end()) {
      args.push_back("--http-listen");
      args.push_back("");
    }
    args.insert(args.end(), extra_.begin(), extra_.end());
    pid_ = fork();
    if (pid_ == 0) {
      const auto log = (dir_ / "sphd.log").string();
      freopen(log.c_str(), "a", stderr);
      freopen(log.c_str(), "a", stdout);
      if (address_space_ > 0) {
        const rlimit lim{address_space_, address_space_};
        setrlimit(RLIMIT_AS, &lim);
      }
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    // As long as sphd runs, up to 300 s: how long a start takes on a loaded machine is not what
    // the tests check (tests/common/process.sh, served).
    for (int i = 0; i < 6000 && !std::filesystem::exists(port_file); ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("sphd exited at start; see " + (dir_ / "sphd.log").string());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!std::filesystem::exists(port_file)) throw std::runtime_error("sphd did not start within 300 s");
  }
  bool running() const {
    return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0;
  }
  pid_t pid() const { return pid_; }
  // SIGTERM (or `sig`) and wait; returns the exit status.
  int stop(int sig = SIGTERM) {
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  void kill9() {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }

  std::shared_ptr<grpc::Channel> channel() const {
    return grpc::CreateChannel(address(), grpc::InsecureChannelCredentials());
  }
  std::unique_ptr<v1::SimulationService::Stub> stub() const { return v1::SimulationService::NewStub(channel()); }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> extra_;
  int port_;
  rlim_t address_space_ = 0;
  pid_t pid_ = -1;
};

}  // namespace sph::test
