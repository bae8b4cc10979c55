"""The distributed engine of tools/tune and tools/validate-followers: Dask distributed.

A LocalCluster of one single-threaded worker process per core by default (each worker runs one
mht_sim at a time), or the scheduler at ADDR (`dask-scheduler` on one machine, `dask-worker
ADDR` on each machine that has the same mht_sim path). sim_run.py is shipped to the workers
with upload_file, so they need only Debian's python3-distributed and the mht_sim binary.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sim_run  # noqa: E402


class Engine:
    def __init__(self, scheduler=None, workers=None, wait_workers=1):
        from distributed import Client, LocalCluster
        self.cluster = None
        if scheduler:
            self.client = Client(scheduler, timeout="30s")
        else:
            n = workers or os.cpu_count() or 2
            self.cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                        dashboard_address=":0", silence_logs=40)
            self.client = Client(self.cluster)
        self.client.wait_for_workers(max(1, wait_workers if scheduler else 1), timeout=60)
        self.client.upload_file(os.path.join(HERE, "sim_run.py"))

    def worker_count(self):
        return len(self.client.scheduler_info().get("workers", {}))

    def where(self):
        return self.client.scheduler.address

    def run_all(self, jobs, should_stop=lambda: False):
        """jobs: dicts of sim_run.run's keyword arguments. Returns their figures in order.
        Raises Stopped (the runs cancelled) as soon as should_stop() says so."""
        from distributed import wait
        futures = [self.client.submit(sim_run.run, pure=False, **j) for j in jobs]
        while True:
            try:
                wait(futures, timeout=0.5)
                break
            except TimeoutError:
                pass
            if should_stop():
                self.client.cancel(futures)
                raise Stopped()
        return self.client.gather(futures)

    def close(self):
        self.client.close()
        if self.cluster:
            self.cluster.close()


class Stopped(Exception):
    """The search was asked to stop while runs were under way."""
