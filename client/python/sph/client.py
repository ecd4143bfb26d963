"""The sph.v1.SimulationService service from Python: connect, submit, watch, fetch (docs/python.md).

Every failure is one of the exceptions below, with the daemon's message; a bad case is a
CaseError that lists each field, its value and why, as sphctl prints them.
"""
from __future__ import annotations

import json
import os
import re
import time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import grpc
import yaml
from google.protobuf import json_format

from ._health import health_pb2, health_pb2_grpc
from ._rpc import error_details_pb2, status_pb2
from .v1 import case_pb2, service_pb2, service_pb2_grpc

DEFAULT_SERVER = "127.0.0.1:50051"
CaseLike = Union[str, os.PathLike, Mapping[str, Any], case_pb2.CaseSpec]


class ServiceError(Exception):
    """A call sphd refused or could not answer. `code` is the gRPC status code's name; `reason`
    the daemon's machine-readable reason (QUEUE_FULL, CASE_TOO_LARGE, ...; docs/api.md), or ""."""

    def __init__(self, code: str, message: str, reason: str = ""):
        super().__init__(message)
        self.code = code
        self.message = message
        self.reason = reason


class ConnectionError(ServiceError):  # noqa: A001 (the daemon's side of the builtin's meaning)
    """sphd cannot be reached (not running, wrong address, TLS mismatch) or is shutting down."""


class AuthError(ServiceError):
    """The daemon needs a token, or the one given is not valid."""


class NotFound(ServiceError):
    """No such job, sweep or file (or one of another user's)."""


class FieldViolation:
    """One bad field of a case: its path, the value as written, and why."""

    def __init__(self, path: str, value: str, reason: str):
        self.path, self.value, self.reason = path, value, reason

    def __repr__(self) -> str:
        return f"FieldViolation({self.path!r}, {self.value!r}, {self.reason!r})"

    def __str__(self) -> str:
        return f"{self.path or 'case'}{' = ' + self.value if self.value else ''}: {self.reason}"


class CaseError(ServiceError):
    """The case is not valid; `violations` lists every bad field."""

    def __init__(self, message: str, violations: List[FieldViolation]):
        super().__init__("INVALID_ARGUMENT", message)
        self.violations = violations


# "  path = value: reason" or "  path: reason", one per line after the first, after
# "line L, column C: " where the case file holds the field (docs/api.md).
_VIOLATION = re.compile(r"^\s+(?:line \d+, column \d+: )?(?P<path>[^=:]*?)(?: = (?P<value>.*?))?: (?P<reason>.*)$")


def _violations(message: str) -> List[FieldViolation]:
    out = []
    for line in message.splitlines()[1:]:
        m = _VIOLATION.match(line)
        if m:
            out.append(FieldViolation(m["path"].strip(), m["value"] or "", m["reason"]))
    return out


def _details(e: grpc.RpcError):
    """The google.rpc error details of a refused call: (field violations, ErrorInfo reason)."""
    violations, reason = None, ""
    for key, value in (e.trailing_metadata() or ()):
        if key != "grpc-status-details-bin":
            continue
        status = status_pb2.Status.FromString(value)
        for any_detail in status.details:
            if any_detail.Is(error_details_pb2.BadRequest.DESCRIPTOR):
                b = error_details_pb2.BadRequest()
                any_detail.Unpack(b)
                # The value is in the message's line for the field ("path = value: reason").
                values = {x.path: x.value for x in _violations(e.details() or "")}
                violations = [FieldViolation(v.field, values.get(v.field, ""), v.description)
                              for v in b.field_violations]
            elif any_detail.Is(error_details_pb2.ErrorInfo.DESCRIPTOR):
                info = error_details_pb2.ErrorInfo()
                any_detail.Unpack(info)
                reason = info.reason
    return violations, reason


def _error(e: grpc.RpcError, server: str) -> ServiceError:
    code = e.code()
    name = code.name if code is not None else "UNKNOWN"
    message = e.details() or ""
    violations, reason = _details(e) if hasattr(e, "trailing_metadata") else (None, "")
    if code == grpc.StatusCode.INVALID_ARGUMENT:
        return CaseError(message, violations if violations is not None else _violations(message))
    if code == grpc.StatusCode.UNAUTHENTICATED:
        return AuthError(name, message + " (give token=..., or set SPH_TOKEN)", reason)
    if code == grpc.StatusCode.NOT_FOUND:
        return NotFound(name, message, reason)
    if code in (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED):
        return ConnectionError(name, f"cannot reach sphd at {server}: {message}", reason)
    return ServiceError(name, message, reason)


_PATH = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*|\[\d{1,6}\])*")


def _set_path(root: Dict[str, Any], path: str, value: Any) -> None:
    """Sets one field of a case dict by its path, as `sphctl --set` takes it: names with dots,
    [i] for a list item (an existing one, or the next, which adds it)."""
    if not _PATH.fullmatch(path):
        why = "not a field path (names with dots, [i] for a list item)"
        raise CaseError(f"the case is not valid\n  {path}: {why}", [FieldViolation(path, "", why)])
    steps = re.findall(r"[A-Za-z_][A-Za-z0-9_]*|\[\d+\]", path)
    cur: Any = root
    for k, step in enumerate(steps):
        last = k == len(steps) - 1
        if step.startswith("["):
            i = int(step[1:-1])
            if not isinstance(cur, list) or i > len(cur):
                n = len(cur) if isinstance(cur, list) else 0
                why = f"{step}: the list has {n} items; an index may name one of them or the next ({n})"
                raise CaseError(f"the case is not valid\n  {path}: {why}", [FieldViolation(path, "", why)])
            if i == len(cur):
                cur.append({})
            if last:
                cur[i] = value
            else:
                if cur[i] is None:
                    cur[i] = [] if steps[k + 1].startswith("[") else {}
                cur = cur[i]
        else:
            if not isinstance(cur, dict):
                why = f"'{step}' is not inside a message"
                raise CaseError(f"the case is not valid\n  {path}: {why}", [FieldViolation(path, "", why)])
            if last:
                cur[step] = value
            else:
                if cur.get(step) is None:
                    cur[step] = [] if steps[k + 1].startswith("[") else {}
                cur = cur[step]


def _enum_prefix(enum) -> str:
    return re.sub(r"(?<!^)([A-Z])", r"_\1", enum.name).upper() + "_"


def _wire_enum_name(enum, text: str) -> str:
    """An enum value as a case file may write it (its short name, `wendland_c2`, in any case; the
    wire name; an older release's, `SHIFTING_FULL`, `X_MIN`) as its wire name, by the rule
    sphctl and sphd read it (caselib's yaml_check.cpp); anything else as it is, for protobuf to refuse."""
    prefix, upper = _enum_prefix(enum), text.upper()
    for v in enum.values:
        if v.number == 0 and "UNSPECIFIED" in v.name:
            continue
        short = v.name[len(prefix):] if v.name.startswith(prefix) else v.name
        if upper in (short, v.name):
            return v.name
        head = upper[:-len(short)] if upper.endswith(short) else ""
        if head.endswith("_") and prefix.startswith(head):
            return v.name
    return text


def _wire_enum_names(data: Any, descriptor) -> None:
    """Rewrites, in place, every enum value of a case dict to its wire name (ParseDict's)."""
    if not isinstance(data, dict):
        return
    for key, value in data.items():
        f = descriptor.fields_by_name.get(key) or next((x for x in descriptor.fields if x.json_name == key), None)
        if f is None:
            continue
        items = value if isinstance(value, list) else [value]
        if f.enum_type is not None:
            fixed = [_wire_enum_name(f.enum_type, x) if isinstance(x, str) else x for x in items]
            data[key] = fixed if isinstance(value, list) else fixed[0]
        elif f.message_type is not None and not f.message_type.GetOptions().map_entry:
            for x in items:
                _wire_enum_names(x, f.message_type)


def load_case(case: CaseLike, overrides: Optional[Mapping[str, Any]] = None) -> case_pb2.CaseSpec:
    """A case from a file (YAML or JSON), YAML text, a dict or a CaseSpec, with overrides
    {path: value} applied (a str value is read as YAML, as `sphctl --set` reads it)."""
    if isinstance(case, case_pb2.CaseSpec):
        data: Dict[str, Any] = json_format.MessageToDict(case, preserving_proto_field_name=True)
    elif isinstance(case, Mapping):
        data = json.loads(json.dumps(case))  # a deep copy, and only JSON's types
    else:
        text = str(case)
        if isinstance(case, os.PathLike) or (("\n" not in text) and os.path.exists(text)):
            with open(case, encoding="utf-8") as f:
                text = f.read()
        elif "\n" not in text and ":" not in text:
            raise FileNotFoundError(f"{text}: no such case file")
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as e:
            raise CaseError(f"the case is not valid\n  case: not valid YAML or JSON: {e}",
                            [FieldViolation("", "", f"not valid YAML or JSON: {e}")]) from None
        if not isinstance(data, dict):
            why = "a case must be a map of fields (YAML or a JSON object)"
            raise CaseError(f"the case is not valid\n  case: {why}", [FieldViolation("", "", why)])
    for path, value in (overrides or {}).items():
        _set_path(data, path, yaml.safe_load(value) if isinstance(value, str) else value)
    if data.get("parameters") or data.get("expressions"):
        why = ("the case has parameters, whose expressions sphd works out: give its path or text to submit() "
               "or sweep() (sph.load_case reads cases of plain numbers)")
        raise CaseError(f"the case is not valid\n  parameters: {why}", [FieldViolation("parameters", "", why)])
    _wire_enum_names(data, case_pb2.CaseSpec.DESCRIPTOR)
    try:
        return json_format.ParseDict(data, case_pb2.CaseSpec())
    except json_format.ParseError as e:
        raise CaseError(f"the case is not valid\n  case: {e}", [FieldViolation("", "", str(e))]) from None


def _value_text(v: Any) -> str:
    """A value as an override carries it: text as is (a number, an enum name, an expression),
    anything else as JSON (0.1, true, a list)."""
    return v if isinstance(v, str) else json.dumps(v)


def _overrides(overrides: Optional[Mapping[str, Any]]) -> List[service_pb2.Override]:
    return [service_pb2.Override(path=str(p), value=_value_text(v)) for p, v in (overrides or {}).items()]


def _case_source(case: CaseLike) -> Tuple[Optional[case_pb2.CaseSpec], str]:
    """A case to send: a CaseSpec as it is, anything else as the text sphd parses (a file's, YAML
    text, a dict as JSON), so that its parameters, expressions and errors are read by the
    daemon's own rules, with lines and columns."""
    if isinstance(case, case_pb2.CaseSpec):
        return case, ""
    if isinstance(case, Mapping):
        return None, json.dumps(case)
    text = str(case)
    if isinstance(case, os.PathLike) or (("\n" not in text) and os.path.exists(text)):
        with open(case, encoding="utf-8") as f:
            return None, f.read()
    if "\n" not in text and ":" not in text:
        raise FileNotFoundError(f"{text}: no such case file")
    return None, text


_DEVICES = {"auto": service_pb2.DEVICE_AUTO, "cpu": service_pb2.DEVICE_CPU, "cuda": service_pb2.DEVICE_CUDA}


def _cluster(cluster: Optional[Mapping[str, str]]) -> Optional[service_pb2.ClusterRequest]:
    if not cluster:
        return None
    known = {"partition", "account", "qos", "time_limit"}
    unknown = set(cluster) - known
    if unknown:
        raise ValueError(f"cluster: {sorted(unknown)} not among {sorted(known)}")
    return service_pb2.ClusterRequest(**{k: str(v) for k, v in cluster.items()})


def _device(device: str) -> int:
    if device not in _DEVICES:
        raise ValueError(f"device: {device!r} is not one of auto, cpu, cuda")
    return _DEVICES[device]


def _plain_file_name(name: str) -> bool:
    return bool(re.fullmatch(r"[A-Za-z0-9._-]{1,128}", name)) and name not in (".", "..")


class Client:
    """A connection to one sphd. Use connect(); close() (or a with block) ends it."""

    def __init__(self, server: Optional[str] = None, token: Optional[str] = None, tls_ca: Optional[str] = None,
                 tls: bool = False, timeout: float = 30.0):
        self.server = server or os.environ.get("SPH_SERVER") or DEFAULT_SERVER
        token = token if token is not None else os.environ.get("SPH_TOKEN") or None
        if token is not None and (not token or any(c.isspace() for c in token)):
            raise ValueError("token: must be a non-empty string without spaces")
        self.timeout = timeout
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        if tls_ca is not None or tls:
            roots = None
            if tls_ca is not None:
                try:
                    with open(tls_ca, "rb") as f:
                        roots = f.read()
                except OSError as e:
                    raise ValueError(f"tls_ca: cannot read {tls_ca}: {e.strerror}") from None
                if b"-----BEGIN CERTIFICATE-----" not in roots:
                    raise ValueError(f"tls_ca: {tls_ca} is not a PEM certificate")
            self._channel = grpc.secure_channel(self.server, grpc.ssl_channel_credentials(root_certificates=roots))
        else:
            self._channel = grpc.insecure_channel(self.server)
        self._stub = service_pb2_grpc.SimulationServiceStub(self._channel)
        self._health = health_pb2_grpc.HealthStub(self._channel)

    def close(self) -> None:
        self._channel.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _call(self, method: Callable, request: Any, timeout: Optional[float] = None) -> Any:
        try:
            return method(request, metadata=self._metadata, timeout=timeout or self.timeout)
        except grpc.RpcError as e:
            raise _error(e, self.server) from None

    def health(self, service: str = "") -> str:
        """SERVING or NOT_SERVING (no token needed)."""
        try:
            r = self._health.Check(health_pb2.HealthCheckRequest(service=service), timeout=self.timeout)
        except grpc.RpcError as e:
            raise _error(e, self.server) from None
        return health_pb2.HealthCheckResponse.ServingStatus.Name(r.status)

    def submit(self, case: CaseLike, overrides: Optional[Mapping[str, Any]] = None, device: str = "auto",
               priority: int = 0, label: str = "", cluster: Optional[Mapping[str, str]] = None) -> service_pb2.Job:
        """Validates and queues one case; returns the queued job (its id is job.id). `cluster`
        ({"partition": ..., "account": ..., "qos": ..., "time_limit": ...}) is what the job asks of a
        daemon's Slurm cluster; each key left out takes the daemon's setting."""
        req = service_pb2.SubmitCaseRequest(device=_device(device), priority=priority, label=label,
                                            cluster=_cluster(cluster), overrides=_overrides(overrides))
        spec, text = _case_source(case)
        if spec is not None:
            req.spec.CopyFrom(spec)
        else:
            req.case_text = text
        return self._call(self._stub.SubmitCase, req).job

    def sweep(self, case: CaseLike, grid: Optional[Mapping[str, Sequence[Any]]] = None,
              points: Optional[Sequence[Mapping[str, Any]]] = None, overrides: Optional[Mapping[str, Any]] = None,
              device: str = "auto", priority: int = 0, label: str = "", study_error: str = "",
              cluster: Optional[Mapping[str, str]] = None) -> service_pb2.Sweep:
        """One job per point: of the product of `grid` {path or parameter: [values]}, or of the list
        `points` [{path or parameter: value}]; `overrides` apply to the base case first, for every
        point. Returns the sweep. A parameter of the case is set by its name:
        sweep("cases/y_junction_2d.yaml", points=[{"U_oil": 0.085, "U_water": 0.16}])."""
        if (grid is None) == (points is None):
            raise ValueError("give grid {name: [values]} or points [{name: value}], one of the two")
        req = service_pb2.SubmitSweepRequest(device=_device(device), priority=priority, label=label,
                                             study_error=study_error, cluster=_cluster(cluster),
                                             base_overrides=_overrides(overrides))
        if grid is not None:
            if not grid:
                raise ValueError("grid: give at least one {path: [values]}")
            for path, values in grid.items():
                if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
                    raise ValueError(f"grid[{path!r}]: give a list of values")
                req.grid.axes.add(path=path, values=[_value_text(v) for v in values])
        else:
            if not points:
                raise ValueError("points: give at least one {path: value}")
            for k, p in enumerate(points):
                if not isinstance(p, Mapping) or not p:
                    raise ValueError(f"points[{k}]: give a map {{path or parameter: value}}")
                req.list.points.add(overrides=_overrides(p))
        spec, text = _case_source(case)
        if spec is not None:
            req.base.CopyFrom(spec)
        else:
            req.base_text = text
        return self._call(self._stub.SubmitSweep, req).sweep

    def get(self, job_id: str) -> service_pb2.Job:
        return self._call(self._stub.GetJob, service_pb2.GetJobRequest(id=job_id)).job

    def job_case(self, job_id: str) -> case_pb2.CaseSpec:
        """The case a job runs, as sphd admitted it: every expression worked out, the sweep
        point's overrides applied (its parameters and expressions beside the numbers)."""
        return self._call(self._stub.GetJob, service_pb2.GetJobRequest(id=job_id)).spec

    def get_sweep(self, sweep_id: str) -> service_pb2.Sweep:
        return self._call(self._stub.GetSweep, service_pb2.GetSweepRequest(id=sweep_id)).sweep

    def list(self, states: Sequence[str] = (), sweep: str = "", limit: int = 0) -> List[service_pb2.Job]:
        """Jobs newest first; states by name ("running", "COMPLETED", ...)."""
        codes = []
        for s in states:
            name = "JOB_STATE_" + s.upper()
            if name not in service_pb2.JobState.keys() or name == "JOB_STATE_UNSPECIFIED":
                raise ValueError(f"states: {s!r} is not one of queued, running, completed, failed, cancelled")
            codes.append(service_pb2.JobState.Value(name))
        req = service_pb2.ListJobsRequest(states=codes, sweep_id=sweep, limit=limit)
        return list(self._call(self._stub.ListJobs, req).jobs)

    def cancel(self, job_id: str) -> service_pb2.Job:
        return self._call(self._stub.CancelJob, service_pb2.CancelJobRequest(id=job_id)).job

    def watch(self, job_id: str, on_progress: Optional[Callable[[service_pb2.ProgressEvent], None]] = None,
              on_log: Optional[Callable[[service_pb2.LogEvent], None]] = None, reconnect_s: float = 60.0,
              timeout: Optional[float] = None) -> service_pb2.Job:
        """Follows a job to its end and returns it with its result. A daemon that restarts meanwhile
        is watched again from the last event seen, for up to `reconnect_s` seconds of absence;
        `timeout`: wall seconds in all (None: no limit)."""
        after = 0
        deadline = time.monotonic() + timeout if timeout else None
        gone_since: Optional[float] = None
        while True:
            remaining = None if deadline is None else max(0.0, deadline - time.monotonic())
            req = service_pb2.WatchJobRequest(id=job_id, after_sequence=after)
            try:
                for response in self._stub.WatchJob(req, metadata=self._metadata, timeout=remaining):
                    e = response.event
                    gone_since = None
                    if e.WhichOneof("event") != "status":
                        after = max(after, e.sequence)
                    kind = e.WhichOneof("event")
                    if kind == "status":
                        continue  # the job as it stands, and heartbeats: no number of their own
                    if kind == "progress" and on_progress:
                        on_progress(e.progress)
                    elif kind == "log" and on_log:
                        on_log(e.log)
                    elif kind == "finished":
                        return e.finished
            except grpc.RpcError as e:
                err = _error(e, self.server)
                if not isinstance(err, ConnectionError) or e.code() == grpc.StatusCode.DEADLINE_EXCEEDED:
                    raise err from None
                gone_since = gone_since or time.monotonic()
                if time.monotonic() - gone_since > reconnect_s:
                    raise err from None
                time.sleep(0.5)

    def fetch(self, job_id: str, directory: Union[str, os.PathLike], files: Sequence[str] = ()) -> Dict[str, str]:
        """Downloads a job's result files (all of Job.files, or those named) into `directory`;
        returns {name: path}. A broken download resumes from its .part file."""
        names = list(files) or list(self.get(job_id).files)
        for n in names:
            if not _plain_file_name(n):
                raise ValueError(f"files: {n[:120]!r} is not a plain file name (letters, digits, '.', '_', '-')")
        os.makedirs(directory, exist_ok=True)
        out = {}
        for name in names:
            final = os.path.join(directory, name)
            part = final + ".part"
            offset = os.path.getsize(part) if os.path.exists(part) else 0
            req = service_pb2.FetchFileRequest(job_id=job_id, name=name, offset=offset)
            try:
                with open(part, "ab") as f:
                    for chunk in self._stub.FetchFile(req, metadata=self._metadata, timeout=3600):
                        f.write(chunk.data)
            except grpc.RpcError as e:
                if e.code() == grpc.StatusCode.OUT_OF_RANGE:
                    os.remove(part)
                raise _error(e, self.server) from None
            os.replace(part, final)
            out[name] = final
        return out

    def run(self, case: CaseLike, directory: Union[str, os.PathLike], overrides: Optional[Mapping[str, Any]] = None,
            **kw: Any) -> service_pb2.Job:
        """submit, watch to the end, fetch into `directory`: the whole of `sphctl run`."""
        on_progress = kw.pop("on_progress", None)
        job = self.submit(case, overrides, **kw)
        done = self.watch(job.id, on_progress=on_progress)
        if done.files:
            self.fetch(done.id, directory)
        return done


def connect(server: Optional[str] = None, token: Optional[str] = None, tls_ca: Optional[str] = None,
            tls: bool = False, timeout: float = 30.0) -> Client:
    """A client of the sphd at `server` (default: SPH_SERVER, else 127.0.0.1:50051), with a bearer
    token (default: SPH_TOKEN) and TLS when `tls_ca` (PEM roots) or `tls` (the system's) is given."""
    return Client(server, token, tls_ca, tls, timeout)
