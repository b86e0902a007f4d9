# Ablations of the full system on the single-arm and cross-arm sets: perception from ground truth
# instead of rendered images, and the retrieval's k and floor. Each variant is its own set of
# streams; `kecra table` shows one row per variant and mode, `kecra compare` compares databases.
# (A frozen memory scope reads a graph made earlier, e.g. `memory: {scope: frozen, kg: FILE}`
# with a graph exported by a `kecra chat --memory file` session or a copied results run.)
suite: ablations
description: oracle perception, retrieval k and floor, against the full system as it is
seed: 2025
categories:
  single_arm: 40
  cross_arm: 40
modes: [kecra]
llm:
  backend: reference
  seed: 1
perception: rendered
memory:
  scope: fresh
variants:
  - name: full
  - name: oracle-perception
    perception: oracle
  - name: k1
    memory: {k: 1}
  - name: floor-0.6
    memory: {floor: 0.6}
  - name: no-kg
    modes: [no-kg]
