"""The Python client (client/python, package sph) against a real sphd on 127.0.0.1, started here
with two named clients: submit a case dict, watch its progress, fetch its files, read its frames
as NumPy arrays; and each kind of failure as the exception docs/python.md names."""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

import numpy as np

import sph

SPHD = os.environ["SPHD"]
CASES = os.environ["SPH_CASES_DIR"]
ALICE = "alice-token-0123456789"
BOB = "bob-token-0123456789ab"


class ClientAgainstSphd(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="sph_python_")
        tokens = os.path.join(cls.work, "tokens")
        with open(tokens, "w") as f:
            f.write(f"{ALICE} alice\n{BOB} bob\n")
        os.chmod(tokens, 0o600)
        port_file = os.path.join(cls.work, "port")
        cls.log = open(os.path.join(cls.work, "sphd.log"), "w")
        cls.daemon = subprocess.Popen([SPHD, "--listen", "127.0.0.1:0", "--data-dir", os.path.join(cls.work, "data"),
                                       "--port-file", port_file, "--token-file", tokens, "--cpu-threads", "1", "--http-listen", "",
                                       "--progress-interval", "0.05"], stdout=cls.log, stderr=cls.log)
        for _ in range(400):
            if os.path.exists(port_file) or cls.daemon.poll() is not None:
                break
            time.sleep(0.05)
        if not os.path.exists(port_file):
            raise RuntimeError(f"sphd did not start; see {cls.log.name}")
        with open(port_file) as f:
            cls.server = f"127.0.0.1:{f.read().strip()}"

    @classmethod
    def tearDownClass(cls):
        cls.daemon.send_signal(signal.SIGTERM)
        cls.daemon.wait(timeout=60)
        cls.log.close()
        shutil.rmtree(cls.work, ignore_errors=True)

    def small_demo(self):
        return {"particle_spacing": 0.04, "time.end_time": 0.1, "time.output_interval": 0.05}

    def test_submit_watch_fetch_and_read_frames(self):
        with sph.connect(self.server, token=ALICE) as c:
            self.assertEqual(c.health(), "SERVING")
            case = sph.load_case(os.path.join(CASES, "demo.yaml"))
            job = c.submit(case, overrides=self.small_demo(), device="cpu", label="from python")
            self.assertEqual(job.owner, "alice")
            seen = []
            done = c.watch(job.id, on_progress=lambda p: seen.append(p.time))
            self.assertEqual(sph.v1.service_pb2.JobState.Name(done.state), "JOB_STATE_COMPLETED")
            self.assertTrue(seen, "progress events arrived")
            self.assertEqual(seen, sorted(seen))
            self.assertAlmostEqual(done.result.t_end, 0.1, places=9)
            out = os.path.join(self.work, "fetched")
            paths = c.fetch(done.id, out)
            self.assertEqual(set(paths), {"frames.h5", "frames.xdmf", "summary.json", "job.log"})
            frames = list(sph.open_frames(paths["frames.h5"]))
            self.assertEqual([round(f.time, 9) for f in frames], [0.0, 0.05, 0.1])
            f0 = frames[0]
            self.assertEqual(f0.position.shape, (len(f0.pressure), 3))
            self.assertEqual(f0.position.dtype, np.float64)
            self.assertGreater(int(f0.fluid.sum()), 0)
            self.assertEqual(done.result.particles, len(f0.pressure))
            # Bob sees none of Alice's jobs.
            with sph.connect(self.server, token=BOB) as b:
                self.assertNotIn(job.id, [j.id for j in b.list()])
                with self.assertRaises(sph.NotFound):
                    b.get(job.id)

    def test_a_bad_case_names_each_field(self):
        with sph.connect(self.server, token=ALICE) as c:
            with self.assertRaises(sph.CaseError) as e:
                c.submit(os.path.join(CASES, "demo.yaml"),
                         overrides={"particle_spacing": -1, "fluid.density": 0}, device="cpu")
            paths = {v.path for v in e.exception.violations}
            self.assertIn("particle_spacing", paths)
            self.assertIn("fluid.density", paths)
            values = {v.path: v.value for v in e.exception.violations}
            self.assertEqual(values["particle_spacing"], "-1")
            with self.assertRaises(sph.CaseError):
                sph.load_case({"particle_spacng": 0.01})  # an unknown field
            with self.assertRaises(sph.CaseError):
                sph.load_case(os.path.join(CASES, "demo.yaml"), {"fluid_blocks[5].velocity.x": 1})
            with self.assertRaises(sph.CaseError):
                sph.load_case(os.path.join(CASES, "demo.yaml"), {"fluid_blocks[-1]": 1})
            with self.assertRaises(FileNotFoundError):
                sph.load_case("no_such_case.yaml")

    def test_a_sweep_over_parameters_is_worked_out_by_sphd(self):
        """A case with parameters, sent as text: each point sets them by name, sphd works out the
        numbers written with them, and GetJob returns the case it admitted."""
        case = {"name": "param_demo", "dimensions": 2, "particle_spacing": 0.04,
                "parameters": {"H": {"value": 0.5, "unit": "m"}, "W": 1.0},
                "fluid": {"density": 1000, "viscosity": {"artificial": {"alpha": 0.05}}},
                "gravity": {"y": -9.81},
                "fluid_blocks": [{"name": "water", "box": {"min": {"x": 0, "y": 0}, "max": {"x": "W", "y": "H"}}}],
                "containers": [{"inner": {"min": {"x": 0, "y": 0}, "max": {"x": "2 * W", "y": 1}},
                                "walls": ["SIDE_X_MIN", "SIDE_X_MAX", "SIDE_Y_MIN"]}],
                "time": {"end_time": 0.02, "output_interval": 0.01}}
        with sph.connect(self.server, token=ALICE) as c:
            sweep = c.sweep(case, points=[{"H": 0.3}, {"H": 0.6, "W": 0.8}], overrides={"time.end_time": 0.01},
                            device="cpu", label="python parameters")
            self.assertEqual(len(sweep.job_ids), 2)
            got = {}
            for job_id in sweep.job_ids:
                spec = c.job_case(job_id)
                box = spec.fluid_blocks[0].box
                got[round(box.max.y, 6)] = (box.max.x, spec.containers[0].inner.max.x, spec.time.end_time)
            self.assertEqual(got, {0.3: (1.0, 2.0, 0.01), 0.6: (0.8, 1.6, 0.01)})
            with self.assertRaises(sph.CaseError) as e:
                c.sweep(case, points=[{"H_typo": 0.3}], device="cpu")
            self.assertIn("H_typo", str(e.exception))

    def test_each_failure_is_its_own_exception(self):
        with sph.connect(self.server, token="wrong-token-0123456789") as c:
            with self.assertRaises(sph.AuthError):
                c.list()
        with sph.connect(self.server, token=ALICE) as c:
            with self.assertRaises(sph.NotFound):
                c.get("j0000000000")
            with self.assertRaises(ValueError):
                c.submit(os.path.join(CASES, "demo.yaml"), device="gpu")
            with self.assertRaises(ValueError):
                c.fetch("j0000000000", self.work, files=["../../escape"])
            with self.assertRaises(ValueError):
                c.list(states=["sleeping"])
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            closed = s.getsockname()[1]
        with sph.connect(f"127.0.0.1:{closed}", timeout=2) as c:
            with self.assertRaises(sph.ConnectionError) as e:
                c.list()
            self.assertIn(f"127.0.0.1:{closed}", str(e.exception))
        with self.assertRaises(ValueError):
            sph.connect(self.server, tls_ca=os.path.join(CASES, "demo.yaml"))

    def test_cluster_options_need_a_daemon_on_a_cluster(self):
        with sph.connect(self.server, token=ALICE) as c:
            with self.assertRaises(ValueError):
                c.submit(os.path.join(CASES, "demo.yaml"), device="cpu", cluster={"partion": "gpu"})
            # This daemon runs jobs itself: a job's Slurm request is refused by its field.
            with self.assertRaises(sph.CaseError) as e:
                c.submit(os.path.join(CASES, "demo.yaml"), device="cpu", cluster={"partition": "gpu", "time_limit": "1:00:00"})
            self.assertEqual([v.path for v in e.exception.violations], ["cluster"])

    def test_a_refusal_names_its_reason(self):
        with sph.connect(self.server, token=ALICE) as c:
            with self.assertRaises(sph.NotFound) as e:
                c.get("j0000000000")
            self.assertEqual(e.exception.reason, "NOT_FOUND")
        with sph.connect(self.server, token="wrong-token-0123456789") as c:
            with self.assertRaises(sph.AuthError) as e:
                c.list()
            self.assertEqual(e.exception.reason, "TOKEN_INVALID")

    def test_the_health_stubs_live_beside_grpcio(self):
        import grpc
        self.assertTrue(hasattr(grpc, "insecure_channel"), "grpc is grpcio, not a generated package")
        from sph._health import health_pb2
        self.assertEqual(health_pb2.HealthCheckRequest.DESCRIPTOR.full_name, "grpc.health.v1.HealthCheckRequest")


if __name__ == "__main__":
    unittest.main()
