# marinabench — two commands do all set-up: `make demo` and `make test`.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
CONSTRAINTS := constraints/local-cpu.txt
DEMO_DIR := demo

.PHONY: demo test test-all lint docs docs-serve clean-demo venv reproduce estuary

# Install torch first from the local CPU wheel, then the project under the same constraints,
# so pip can never resolve a newer (CUDA) torch.
$(VENV)/.installed: pyproject.toml $(CONSTRAINTS)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -c $(CONSTRAINTS) torch==2.13.0
	$(PY) -m pip install -q -c $(CONSTRAINTS) -e '.[dev,docs,video,speed]'  # docs: the site; video: MP4 replays (imageio-ffmpeg); speed: numba's TBB layer
	touch $@

venv: $(VENV)/.installed

# Tests run in parallel (pytest-xdist, one worker per core); `make test-all` adds the slow ones.
test: $(VENV)/.installed
	$(PY) -m pytest -q -n auto -m "not slow"

test-all: $(VENV)/.installed
	$(PY) -m pytest -q -n auto

# ruff, then the stage contracts in pyproject.toml (import-linter; docs/architecture.md).
lint: $(VENV)/.installed
	$(VENV)/bin/ruff check marinabench tests scripts examples
	$(VENV)/bin/lint-imports

# The documentation site -> site/ (open site/index.html). --strict: a broken link, anchor or API
# reference fails the build, as in CI. `make docs-serve` rebuilds on every edit at http://127.0.0.1:8000.
docs: $(VENV)/.installed
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --quiet

docs-serve: $(VENV)/.installed
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs serve

# 1-3 min after the install on 2 cores (docs/getting-started.md); each step says what it does.
demo: $(VENV)/.installed
	@echo "== demo 1/5: 60 routes (40 train, 10 val, 10 test) through the nominal marina -> $(DEMO_DIR)/routes"
	$(VENV)/bin/marinabench gen-routes --layout nominal --train 40 --val 10 --test 10 --seed 0 --out $(DEMO_DIR)/routes --overwrite
	@echo "== demo 2/5: the site map with an example route -> $(DEMO_DIR)/map.png"
	$(VENV)/bin/marinabench map --layout nominal --routes $(DEMO_DIR)/routes --out $(DEMO_DIR)/map.png --overwrite
	@echo "== demo 3/5: a smoke-test PPO policy (--config quick: 6000 steps, not the paper's 2e7) -> $(DEMO_DIR)/run"
	$(VENV)/bin/marinabench train --layout nominal --routes $(DEMO_DIR)/routes --config quick --out $(DEMO_DIR)/run --overwrite
	@echo "== demo 4/5: the baselines, the smoke-test policy and the committed paper policy (ig-rlss, 5 seeds) on the 10 test routes, matched seeds -> $(DEMO_DIR)/compare"
	$(VENV)/bin/marinabench compare --layout nominal --routes $(DEMO_DIR)/routes --split test --selectors always-on,random,eig,myopic,policy=$(DEMO_DIR)/run,ig-rlss=results/paper/policy --seed 0 --out $(DEMO_DIR)/compare --overwrite
	@echo "== demo 5/5: statistics, tables and figures, the paper policy's seed 0 as the candidate -> $(DEMO_DIR)/report"
	$(VENV)/bin/marinabench stats report $(DEMO_DIR)/compare --out $(DEMO_DIR)/report --candidate ig-rlss-s0 --overwrite
	@echo "demo report: $(DEMO_DIR)/report/report.md"

# The paper's experiment at full scale (hours on 2 cores). Every step resumes or skips what is done:
# committed routes and perturbed layouts are reused, the five training seeds resume (two at a time,
# each on one torch thread: measured fastest on two cores), compare skips finished chunks.
PAPER_RUN := results/paper/policy
PAPER_CMP := results/compare/paper
PERTURBED := $(sort $(wildcard layouts/perturbed/nominal-p*.yaml))
reproduce: $(VENV)/.installed
	test -f routes/nominal/manifest.json || $(VENV)/bin/marinabench gen-routes --layout nominal --train 8000 --val 1000 --test 1000 --seed 0 --out routes/nominal
	test -f layouts/perturbed/manifest.json || $(VENV)/bin/marinabench layout perturb --layout nominal --n-layouts 10 --seed 0 --out layouts/perturbed
	$(VENV)/bin/marinabench train --layout nominal --routes routes/nominal --config paper --torch-threads 1 --seeds 0-4 --workers 2 --out $(PAPER_RUN) --resume
	$(VENV)/bin/marinabench compare --layout nominal $(foreach L,$(PERTURBED),--layout $(L)) --routes routes/nominal --split test --n-routes 1000 --selectors always-on,random,eig,myopic,ig-rlss=$(PAPER_RUN) --seed 0 --out $(PAPER_CMP)
	$(VENV)/bin/marinabench stats report $(PAPER_CMP) --out results/paper/report --candidate ig-rlss-s0 --overwrite
	gzip -9 -k -n -f results/paper/report/episode_metrics.csv  # the per-episode table, committed compressed
	$(VENV)/bin/marinabench stats seeds results/paper/report/episode_metrics.csv.gz --candidate-group ig-rlss --baseline eig --out results/paper/seeds --overwrite
	cp $(PAPER_CMP)/manifest.json results/paper/compare_manifest.json
	$(VENV)/bin/marinabench bench scaling --layout nominal --out results/paper/scaling.png --csv results/paper/scaling.csv
	@echo "report: results/paper/report/report.md"

# The second example site: its layout and routes are committed; the baselines compared
# on its 1000 test routes (about 5 min on 2 cores), then the report.
ESTUARY_CMP := results/compare/estuary
estuary: $(VENV)/.installed
	test -f routes/estuary/manifest.json || $(VENV)/bin/marinabench gen-routes --layout estuary --train 8000 --val 1000 --test 1000 --seed 0 --out routes/estuary
	$(VENV)/bin/marinabench compare --layout estuary --routes routes/estuary --split test --selectors always-on,random,eig,myopic --seed 0 --out $(ESTUARY_CMP)
	$(VENV)/bin/marinabench stats report $(ESTUARY_CMP) --out results/estuary/report --overwrite
	gzip -9 -k -n -f results/estuary/report/episode_metrics.csv
	cp $(ESTUARY_CMP)/manifest.json results/estuary/compare_manifest.json
	@echo "report: results/estuary/report/report.md"

clean-demo:
	rm -rf $(DEMO_DIR)
