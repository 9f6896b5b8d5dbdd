# make run   - set everything up and open the explorer on the default scene
# make test  - set everything up and run the test suite
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test reference-images bench bench-full gallery clip clean

$(STAMP): pyproject.toml
	scripts/install-system-deps.sh test
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,bench,video,farm,exr]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/fractalview $(SCENE)

# Two test processes, a test file each at a time (its module fixtures stay in one process): the suite
# waits on other processes (the explorer's frames, the farm's workers, the CLI) as much as it computes, so
# two fill the cores that one leaves idle (405 s -> 228 s on 2 cores, README "Tests")
TEST_PROCESSES ?= 2

test: $(STAMP)
	$(BIN)/python -m pytest -q -n $(TEST_PROCESSES) --dist loadgroup

reference-images: $(STAMP)
	$(BIN)/python tests/reference_images.py

# What accuracy costs: writes docs/scenes.md, docs/objects.md, docs/effects.md, docs/accuracy.md (+ plots),
# docs/mesh.md, docs/animation.md, docs/stability/
bench: $(STAMP)
	$(BIN)/fractalview bench scenes
	$(BIN)/fractalview bench objects
	$(BIN)/fractalview bench effects
	$(BIN)/fractalview bench accuracy
	$(BIN)/fractalview bench mesh
	$(BIN)/fractalview bench animation
	$(BIN)/fractalview bench farm
	$(BIN)/fractalview bench explorer
	$(BIN)/fractalview bench startup
	$(BIN)/fractalview bench cone
	$(BIN)/fractalview bench zoom
	$(BIN)/fractalview bench scale

# Every scene in scenes/ rendered into docs/gallery/ at the final preset (the README's pictures and the
# explorer's scene browser's thumbnails). An animated scene (an [animation] table) is its frame at t=0,
# which the explorer opens it at: its keys and tracks move it off the scene's plain values
gallery: $(STAMP)
	mkdir -p docs/gallery
	for scene in scenes/*.toml; do \
	  name=$$(basename $$scene .toml); \
	  if grep -q '^\[animation\]' $$scene; then \
	    rm -rf build/gallery/$$name && mkdir -p build/gallery && \
	    $(BIN)/fractalview animate $$scene -o build/gallery/$$name/ --frames 0:1 --size 640x360 --quality final && \
	    cp build/gallery/$$name/frame_00000.png docs/gallery/$$name.png || exit 1; \
	  else \
	    $(BIN)/fractalview render $$scene -o docs/gallery/$$name.png --size 640x360 --quality final --overwrite || exit 1; \
	  fi; \
	done

# The README's clip: the Menger orbit as a GIF under 2 MB (256x144, 12 fps, draft quality)
clip: $(STAMP)
	rm -rf build/clip && mkdir -p build
	$(BIN)/fractalview animate scenes/anim_menger_orbit.toml -o build/clip/ --size 256x144 --fps 12 --quality draft
	$(BIN)/python scripts/frames_to_gif.py build/clip docs/menger_orbit.gif 12

bench-full: $(STAMP)
	$(BIN)/fractalview bench scenes
	$(BIN)/fractalview bench objects
	$(BIN)/fractalview bench effects
	$(BIN)/fractalview bench accuracy --full
	$(BIN)/fractalview bench mesh --full
	$(BIN)/fractalview bench animation
	$(BIN)/fractalview bench zoom

clean:
	rm -rf $(VENV) build dist .pytest_cache
