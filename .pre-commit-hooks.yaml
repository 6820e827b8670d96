# armlint as a pre-commit hook: https://pre-commit.com
# Needs the armlint binary on PATH (see the README, "pre-commit").
- id: armlint
  name: armlint
  description: Check Minecraft Forge armature files against the grammar and what Forge does with them.
  entry: armlint check --quiet
  language: system
  files: armatures/.*\.json$
  types: [json]
  pass_filenames: true
