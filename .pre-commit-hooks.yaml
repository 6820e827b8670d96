# armlint as a pre-commit hook: https://pre-commit.com
# Needs the armlint binary on PATH (see the README, "pre-commit").
- id: armlint
  name: armlint
  description: Check Minecraft Forge armatures, animation state machines and the block models they animate, as Forge loads them.
  entry: armlint check --quiet
  language: system
  # A changed model or ASM can break an armature: armlint reports the files whose verdict
  # depends on the ones passed, found from their real place in the pack.
  files: (^|/)(armatures|asms|models)/.*\.json$
  types: [json]
  pass_filenames: true
