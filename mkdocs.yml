site_name: railvib
site_description: Dynamics of railway vehicles running on track and bridges
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
markdown_extensions:
  - tables
  - admonition
  - toc: {permalink: true}
nav:
  - Home: index.md
  - Gallery: gallery/index.md
  - Validation: validation.md
  - Conventions: conventions.md
  - Plots: plots.md
  - Studies: studies.md
  - Performance: performance.md
  - Force laws: force_laws.md
  - Architecture: architecture.md
  - Theory:
      - Coupled system: theory/coupled_system.md
      - Bridges: theory/bridges.md
      - Vehicles: theory/vehicles.md
      - Track: theory/track.md
      - Contact: theory/contact.md
      - Lateral dynamics: theory/lateral.md
      - Nonlinear wagon: theory/nonlinear_wagon.md
      - Trains and force elements: theory/trains.md
      - Irregularity: theory/irregularity.md
      - Comfort: theory/comfort.md
      - Energy balance: theory/energy.md
      - Eurocode: theory/eurocode.md
  - Model reference:
      - Index: reference/index.md
      - Scenario: reference/scenario.md
      - Bridges: reference/bridges.md
      - Vehicles: reference/vehicles.md
      - Track: reference/track.md
      - Contact: reference/contact.md
      - Alignment: reference/alignment.md
      - Irregularity: reference/irregularity.md
