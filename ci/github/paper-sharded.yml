# Purpose: GitHub Actions workflow that fans configs/paper.yaml out over a matrix of four
# shards and merges them. Copy to .github/workflows/ to use it.
name: paper-sharded
on:
  workflow_dispatch:
jobs:
  shard:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - run: build/surecover batch configs/paper.yaml --shard ${{ matrix.shard }}/4 --out out/shard-${{ matrix.shard }}
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: out/shard-${{ matrix.shard }}
  merge:
    needs: shard
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - uses: actions/download-artifact@v4
        with:
          path: out/shards
      - run: build/surecover merge out/shards/shard-* --out out/paper
      - uses: actions/upload-artifact@v4
        with:
          name: paper
          path: out/paper
