"""Where a batch's episodes run: each backend takes the jobs and yields ``(row, episode
text)`` as episodes finish (in any order), running :func:`utak.evaluate.runner.play_job`.

* ``local``: a process pool of ``workers`` processes (started with ``spawn``, so nothing of
  the parent's threads or state is inherited); one worker runs in this process.
* ``ray``: the same function as a Ray task (``num_cpus=1``), at most ``workers`` in flight, on
  the cluster at ``address`` (``ray.init(address=...)``: ``"auto"``, ``"ray://host:10001"``),
  or on a local cluster of ``workers`` CPUs when no address is given. A Ray session already
  open in this process is used as it is and left open. The workers send the episode's text
  back, so the cluster's machines need utak installed but no shared file system.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any

from utak.errors import optional
from utak.evaluate.runner import play_job

BACKENDS = ("local", "ray")
Job = tuple[str, int, str, int, tuple[float, float] | None]
Result = tuple[dict[str, Any], str | None]


def local(jobs: Sequence[Job], workers: int) -> Iterator[Result]:
    """Run the jobs on a process pool of ``workers`` (in this process for one)."""
    if workers <= 1:
        for job in jobs:
            yield play_job(job)
        return
    pending = list(jobs)
    ex = ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"))
    try:
        # Keep a few jobs queued per worker rather than all: a kill or an error then leaves
        # little work started for nothing.
        running: set[Future[Result]] = set()
        while pending or running:
            while pending and len(running) < 2 * workers:
                running.add(ex.submit(play_job, pending.pop(0)))
            done, running = wait(running, return_when=FIRST_COMPLETED)
            for f in done:
                yield f.result()
    finally:
        ex.shutdown(wait=True, cancel_futures=True)


def ray(jobs: Sequence[Job], workers: int, address: str | None = None) -> Iterator[Result]:
    """Run the jobs as Ray tasks, ``workers`` at a time (module docs). Ray is started here,
    at once; the returned iterator shuts it down when it ends (if it started it)."""
    rt = optional("ray", "ray", "utak eval --backend ray")
    started = False
    if not rt.is_initialized():
        if address:
            rt.init(address=address, log_to_driver=False)
        else:
            rt.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        started = True
    return _ray_results(rt, jobs, workers, started)


def _ray_results(rt: Any, jobs: Sequence[Job], workers: int, started: bool) -> Iterator[Result]:
    try:
        remote = rt.remote(num_cpus=1)(play_job)
        pending = list(jobs)
        running: list[Any] = []
        try:
            while pending or running:
                while pending and len(running) < workers:
                    running.append(remote.remote(pending.pop(0)))
                done, running = rt.wait(running, num_returns=1)
                for ref in done:
                    yield rt.get(ref)
        finally:
            for ref in running:
                rt.cancel(ref, force=True)
    finally:
        if started:
            rt.shutdown()


def run(backend: str, jobs: Sequence[Job], workers: int, address: str | None = None) -> Iterator[Result]:
    """The jobs' results on ``backend`` (one of :data:`BACKENDS`)."""
    if backend == "local":
        if address:
            raise ValueError("an address is for the ray backend (--backend ray)")
        return local(jobs, workers)
    if backend == "ray":
        return ray(jobs, workers, address)
    raise ValueError(f"backend {backend!r}: expected one of {', '.join(BACKENDS)}")
