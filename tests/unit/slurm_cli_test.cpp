// What sphd's Slurm backend writes for sbatch and reads back from sbatch and squeue.
#include <gtest/gtest.h>

#include "sph/server/slurm_cli.hpp"

namespace sph::server {
namespace {

TEST(SlurmCli, BatchScriptCarriesTheRequestAndRunsTheWorker) {
  SlurmRequest r;
  r.job_name = "sph-j1";
  r.partition = "gpu";
  r.time_limit = "1:00:00";
  r.gres = "gpu:1";
  r.extra = {"--constraint=h100"};
  const std::string s = sbatch_script(r, "/shared/jobs/j1", "/opt/sph/bin/sphd", "sphd job j1 (duct)");
  EXPECT_EQ(s.rfind("#!/bin/sh\n", 0), 0u);
  for (const char* line : {"#SBATCH --job-name=sph-j1\n", "#SBATCH --output=/shared/jobs/j1/slurm-%j.out\n",
                           "#SBATCH --chdir=/shared/jobs/j1\n", "#SBATCH --no-requeue\n", "#SBATCH --gres=gpu:1\n",
                           "#SBATCH --partition=gpu\n", "#SBATCH --time=1:00:00\n", "#SBATCH --constraint=h100\n",
                           "exec '/opt/sph/bin/sphd' --worker '/shared/jobs/j1'\n"})
    EXPECT_NE(s.find(line), std::string::npos) << line;
  // Unset options are left to the cluster's defaults.
  EXPECT_EQ(s.find("--account"), std::string::npos);
  EXPECT_EQ(s.find("--qos"), std::string::npos);
  // Every #SBATCH line comes before the command: sbatch stops reading them there.
  EXPECT_LT(s.rfind("#SBATCH"), s.find("exec "));
}

TEST(SlurmCli, AQuoteInAPathStaysOneShellWord) {
  EXPECT_EQ(shell_quote("/a b/it's"), "'/a b/it'\\''s'");
}

TEST(SlurmCli, SbatchParsableAnswer) {
  EXPECT_EQ(parse_sbatch_id("123\n"), "123");
  EXPECT_EQ(parse_sbatch_id("456;cluster2\n"), "456");
  EXPECT_FALSE(parse_sbatch_id(""));
  EXPECT_FALSE(parse_sbatch_id("sbatch: error: Batch job submission failed\n"));
}

TEST(SlurmCli, SqueueLinesByJobId) {
  const auto jobs = parse_squeue("12|RUNNING|None|node07\n13|PENDING|PartitionTimeLimit|\n14|NODE_FAIL|NodeDown|node03\nbad line\n");
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs.at("12").state, "RUNNING");
  EXPECT_EQ(jobs.at("12").nodes, "node07");
  EXPECT_EQ(jobs.at("13").reason, "PartitionTimeLimit");
  EXPECT_EQ(jobs.at("13").nodes, "");
  EXPECT_EQ(jobs.at("14").state, "NODE_FAIL");
}

TEST(SlurmCli, WhatEachStateAndReasonMeans) {
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "PREEMPTED", "OUT_OF_MEMORY"})
    EXPECT_TRUE(slurm_state_ended(s)) << s;
  for (const char* s : {"PENDING", "RUNNING", "COMPLETING", "CONFIGURING", "SUSPENDED"}) EXPECT_FALSE(slurm_state_ended(s)) << s;
  EXPECT_TRUE(slurm_end_is_cluster_fault("NODE_FAIL"));
  EXPECT_TRUE(slurm_end_is_cluster_fault("PREEMPTED"));
  EXPECT_FALSE(slurm_end_is_cluster_fault("TIMEOUT"));
  EXPECT_FALSE(slurm_end_is_cluster_fault("FAILED"));
  EXPECT_TRUE(slurm_reason_never_runs("PartitionTimeLimit"));
  EXPECT_TRUE(slurm_reason_never_runs("InvalidAccount"));
  // Waits that end by themselves.
  for (const char* r : {"Resources", "Priority", "ReqNodeNotAvail, UnavailableNodes:vm", "BeginTime", "None"})
    EXPECT_FALSE(slurm_reason_never_runs(r)) << r;
}

TEST(SlurmCli, AControllerThatIsDownIsNotARefusal) {
  EXPECT_TRUE(slurm_error_is_transient(
      "sbatch: error: Batch job submission failed: Unable to contact slurm controller (connect failure)"));
  EXPECT_TRUE(slurm_error_is_transient("sbatch: error: Batch job submission failed: Socket timed out on send/recv operation"));
  EXPECT_FALSE(slurm_error_is_transient("sbatch: error: Batch job submission failed: Invalid partition name specified"));
  EXPECT_FALSE(slurm_error_is_transient("sbatch: error: Batch job submission failed: Invalid account or account/partition combination specified"));
}

}  // namespace
}  // namespace sph::server
