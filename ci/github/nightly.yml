# Purpose: GitHub Actions workflow that runs the paper batch every night (and on demand),
# keeps its result directory and index.html as artifacts, compares it with the committed
# baseline (reports/baselines/summary.csv) and publishes the comparison as the job summary.
# The job fails when a run lost more coverage than the tolerance. Copy to
# .github/workflows/ to use it.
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
      - name: compare with the baseline
        run: build/surecover diff reports/baselines/summary.csv out/paper --markdown out/diff.md --html out/diff.html; status=$?; cat out/diff.md >> "$GITHUB_STEP_SUMMARY"; exit $status
        shell: bash {0}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: paper-diff
          path: out/diff.html
