# Purpose: GitHub Actions workflow that runs, every night (and on demand), the paper batch
# twice, with the default planner (configs/paper.yaml) and with the paper's own graph and
# router (configs/paper-reference.yaml, the fidelity runs), the real maps' batch
# (configs/real-maps.yaml) and the held-out maps' (configs/held-out.yaml). It keeps the
# result directories and index.html as artifacts, compares each with its committed baseline
# (reports/baselines/summary.csv, paper-reference.csv, real-maps.csv, held-out.csv) and publishes the comparisons as the job summary. The
# job fails when a default run lost more coverage than the tolerance or its plan grew by
# more than 10 %, or when a fidelity run lost any coverage (beyond 1e-6: the paper's plans
# must not drift). Copy to .github/workflows/ to use it.
name: nightly
on:
  schedule:
    - cron: "17 2 * * *"
  workflow_dispatch:
jobs:
  paper:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 120
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - name: paper batch
        run: build/surecover batch configs/paper.yaml --out out/paper
      - name: paper batch, the paper's graph and router
        if: always()
        run: build/surecover batch configs/paper-reference.yaml --out out/paper-reference
      - name: real maps batch
        if: always()
        run: build/surecover batch configs/real-maps.yaml --out out/real-maps
      - name: held-out maps batch
        if: always()
        run: build/surecover batch configs/held-out.yaml --out out/held-out
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: paper-results
          path: out/paper
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: paper-index
          path: out/paper/index.html
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: paper-reference-results
          path: out/paper-reference
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: real-maps-results
          path: out/real-maps
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: held-out-results
          path: out/held-out
      - name: compare with the baseline
        if: always()
        run: build/surecover diff reports/baselines/summary.csv out/paper --markdown out/diff.md --html out/diff.html --length-tolerance 0.1; status=$?; cat out/diff.md >> "$GITHUB_STEP_SUMMARY"; exit $status
        shell: bash {0}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: paper-diff
          path: out/diff.html
      - name: compare the paper's planner with its baseline
        if: always()
        run: build/surecover diff reports/baselines/paper-reference.csv out/paper-reference --tolerance 1e-6 --markdown out/diff-reference.md --html out/diff-reference.html; status=$?; cat out/diff-reference.md >> "$GITHUB_STEP_SUMMARY"; exit $status
        shell: bash {0}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: paper-reference-diff
          path: out/diff-reference.html
      - name: compare the real maps with their baseline
        if: always()
        run: build/surecover diff reports/baselines/real-maps.csv out/real-maps --markdown out/diff-real-maps.md --html out/diff-real-maps.html --length-tolerance 0.1; status=$?; cat out/diff-real-maps.md >> "$GITHUB_STEP_SUMMARY"; exit $status
        shell: bash {0}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: real-maps-diff
          path: out/diff-real-maps.html
      - name: compare the held-out maps with their baseline
        if: always()
        run: build/surecover diff reports/baselines/held-out.csv out/held-out --markdown out/diff-held-out.md --html out/diff-held-out.html --length-tolerance 0.1; status=$?; cat out/diff-held-out.md >> "$GITHUB_STEP_SUMMARY"; exit $status
        shell: bash {0}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: held-out-diff
          path: out/diff-held-out.html
