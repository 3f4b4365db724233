# Two commands a newcomer needs (see README "Quick start"):
#   make figures   regenerate every figure and table in figures/
#   make test      run the whole test suite (on every core: pytest-xdist)
# Each target creates .venv and installs the project into it the first time.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: figures test lint clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,lammps]'
	touch $(STAMP)

figures: $(STAMP)
	MPLBACKEND=Agg $(BIN)/dem-edu figures --out figures

test: $(STAMP)
	$(BIN)/ruff check .
	MPLBACKEND=Agg $(BIN)/python -m pytest -n auto

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info
