# Paper Fig. 11 as one sweep: the four bowls of scenes/bowl_1.yaml ... bowl_4.yaml are
# one scene that differs only in the clay's toughness (Table 1: 52.9, 39.6, 33.1, 13.2),
# so they are bowl_1.yaml with that one key varied.
#   fracture sweep scenes/bowls_sweep.yaml                    # here, up to the cores at once
#   fracture sweep scenes/bowls_sweep.yaml --runner slurm --partition P --time 30 --mem 2G
# Writes out/bowls_sweep/: variants/bowl_N.yaml (the expanded scenes), bowl_N/ (each
# run's frames, run.jsonl and checkpoint), sweep.csv and sweep.md (one row per bowl:
# fragments, pieces over 1%, energy, steps, seconds, exit code) and contact_sheet.png
# (a row per bowl). Run it again to resume: finished bowls are skipped.
name: bowls_sweep
base: bowl_1.yaml
list:
  materials.clay.toughness: [52.9, 39.6, 33.1, 13.2]
names: [bowl_1, bowl_2, bowl_3, bowl_4]
