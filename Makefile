# The two commands a new user needs:
#   make demo   - install into .venv; Utak solves the task of figure IV.2 on world 2 (run.gif)
#   make test   - install into .venv and run every test (cargo + pytest)
#   make bench  - every benchmark, with the peers (OpenCV, skan, edt) installed
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python

.PHONY: install demo test test-rust test-python bench

$(VENV)/.ready:
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip "maturin>=1.7,<2"
	touch $@

install: $(VENV)/.ready
	$(VENV)/bin/maturin develop --release -q --extras test

demo: install
	$(VENV)/bin/utak run --world 2 -o run.gif

test-rust:
	cargo test --workspace -q

test-python: install
	$(PY) -m pytest -q
	$(PY) -m mypy python/utak
	$(PY) -m mypy.stubtest utak._core --allowlist tests/stubtest_allowlist.txt

test: test-rust test-python

bench: $(VENV)/.ready
	$(VENV)/bin/maturin develop --release -q --extras test,bench
	cargo bench --workspace
	for b in benchmarks/bench_*.py; do $(PY) $$b; done
