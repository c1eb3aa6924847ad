# The two commands of the README: `make train` (the main job) and `make test` (the suite).
# Both set everything up from a bare Python 3.10+ on first use.
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: setup train test test-fast lint bench clean

$(STAMP): pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	touch $(STAMP)

setup: $(STAMP)

# a short but real MarketQL training against RIYTeam, then its evaluation: a few minutes
train: $(STAMP)
	$(VENV)/bin/marketsoccer train --games 20 --workers 2 --out runs/train-$$(date +%Y%m%d-%H%M%S)

# the whole suite and the lint, as CI runs them
test: lint
	SDL_VIDEODRIVER=dummy $(PY) -m pytest -n 2 -q

# the inner loop: every test but those marked slow, in under 2 minutes on 2 cores
test-fast: $(STAMP)
	SDL_VIDEODRIVER=dummy $(PY) -m pytest -n 2 -q -m "not slow"

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

bench: $(STAMP)
	for b in benchmarks/*.py; do SDL_VIDEODRIVER=dummy $(PY) $$b || exit 1; done

# the compiled kernels' cache too (soccer_env/jit.py: ~/.cache/marketsoccer unless set elsewhere)
clean:
	if [ -x $(PY) ]; then $(PY) -m soccer_env.jit --clear; fi
	rm -rf $(VENV) .pytest_cache build *.egg-info
