# sphd's settings (docs/operations.md). Every key is optional; these are the defaults unless
# marked otherwise. SPHD_<KEY> in the environment (SPHD_DATA_DIR, ...) overrides this file, and
# command-line flags override both.
listen: 127.0.0.1:50051        # host:port; 0.0.0.0:50051 for remote clients (then set a token and TLS)
data_dir: /var/lib/sphd        # jobs.db and jobs/ID/ (frames, summary, log, checkpoint, events)
http_listen: 127.0.0.1:8080    # the JSON API and event streams under /api/v1/; "" for none
# token_file: /etc/sphd/tokens # "TOKEN USER [ROLE]" a line, mode 600; clients send "authorization: Bearer <token>"
insecure: false                # true: allow a non-loopback listen without tokens
# tls_cert: /etc/sphd/cert.pem # with tls_key: serve TLS
# tls_key: /etc/sphd/key.pem
gpus: -1                       # GPUs to schedule on; -1: all the CUDA runtime sees; 0: none
cpu_threads: 0                 # threads all CPU jobs share; 0: every core the daemon may use
cpu_threads_per_job: 0         # threads of one CPU job; 0: all of cpu_threads (one CPU job at a time)
checkpoint_interval_s: 60      # wall seconds between a running job's checkpoints
progress_interval_s: 0.5       # wall seconds between progress events
max_queued: 1000               # queued + running jobs beyond which submits are refused
max_particles: 0               # largest case accepted; 0: half the memory at ~1 KB a particle
max_run_time_s: 0              # wall seconds one run of a job may take (then FAILED, wall_time); 0: no limit
log_level: info                # trace, debug, info, warn, error
backend: local                 # where jobs run: local (this machine) or slurm (sbatch; docs/operations.md, "Slurm")
# slurm_partition: gpu         # sbatch --partition; unset: the cluster's default
# slurm_account: cfd           # sbatch --account
# slurm_qos: normal            # sbatch --qos
# slurm_time_limit: "4:00:00"  # sbatch --time; unset: the partition's
slurm_gpu_gres: "gpu:1"        # what a GPU job asks for; "": the cluster has no GPUs (jobs run on CPUs)
slurm_cpus_per_job: 1          # cores (and threads) of a CPU job
slurm_sbatch_options: []       # more sbatch options, e.g. ["--constraint=h100"]
# slurm_worker_command: /opt/sph/bin/sphd  # sphd's path on the nodes; unset: this sphd's own path
slurm_poll_interval_s: 1       # seconds between squeue calls
slurm_max_requeues: 2          # times a job whose node failed (or was preempted) is sent again
