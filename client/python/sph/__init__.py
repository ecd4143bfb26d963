"""sph: a Python client of sphd, the SPH simulation daemon.

    import sph
    with sph.connect("127.0.0.1:50051", token=None) as c:
        job = c.submit("cases/demo.yaml", overrides={"time.end_time": 0.2})
        done = c.watch(job.id, on_progress=lambda p: print(f"{p.time:.3f} s"))
        paths = c.fetch(done.id, "runs/demo")
        for frame in sph.open_frames(paths["frames.h5"]):
            print(frame.time, frame.position.shape)

The messages are the service's own (sph.v1, generated from proto/ at build time); docs/python.md
describes every call.
"""
from .client import (AuthError, CaseError, Client, ConnectionError, FieldViolation, NotFound, ServiceError,
                     connect, load_case)
from .frames import Frame, case_of, last_frame, open_frames

__all__ = ["AuthError", "CaseError", "Client", "ConnectionError", "FieldViolation", "Frame", "NotFound",
           "ServiceError", "case_of", "connect", "last_frame", "load_case", "open_frames"]
