site_name: marinabench
site_description: Benchmarking and statistics for learned sensor selection in maritime surveillance
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Tutorials:
      - Reproduce the paper: tutorials/reproduce-paper.md
      - Bring your own site: tutorials/own-site.md
      - Plug in a selector or tracker: tutorials/plugins.md
      - k-of-N subsets under an energy budget: tutorials/k-of-n-budget.md
      - Day and night: tutorials/day-night.md
      - One policy for any site: tutorials/any-site.md
      - Replay an episode: tutorials/replay.md
      - The Python API: tutorials/python-api.md
  - Concepts:
      - The world: concepts/world.md
      - Sensors: concepts/sensors.md
      - The filter: concepts/filter.md
      - The reward: concepts/reward.md
      - The observation: concepts/observation.md
  - Specification: spec.md
  - Statistics: statistics.md
  - Results: results.md
  - Performance:
      - Training speed: performance.md
      - Benchmarks: benchmarks.md
  - Architecture: architecture.md
  - Reference:
      - Command line: reference/cli.md
      - Python API: reference/api.md
      - core: reference/api/core.md
      - sensing: reference/api/sensing.md
      - site: reference/api/site.md
      - trackers: reference/api/trackers.md
      - sim: reference/api/sim.md
      - envs: reference/api/envs.md
      - selection: reference/api/selection.md
      - evaluation: reference/api/evaluation.md
      - analysis: reference/api/analysis.md
      - training: reference/api/training.md
  - Changelog: changelog.md

markdown_extensions:
  - admonition
  - attr_list
  - def_list
  - footnotes
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
  - pymdownx.superfences:
      custom_fences:
        - name: mermaid
          class: mermaid
          format: !!python/name:pymdownx.superfences.fence_code_format
  - mkdocs-click

extra_javascript:
  - javascripts/mathjax.js
  - https://unpkg.com/mathjax@3/es5/tex-mml-chtml.js

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_submodules: false
            members_order: source
            filters: ["!^_"]
            heading_level: 2

hooks:
  - docs/hooks.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
