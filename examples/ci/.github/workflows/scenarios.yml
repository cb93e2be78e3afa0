# GitHub Actions: every scenario under scenarios/; the JUnit report and the failing scenarios'
# outputs kept as artifacts (a test-report action can read report.xml).
name: scenarios
on: [push, pull_request]
jobs:
  scenarios:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
        with: {submodules: true}
      - run: bash swarmbox/scripts/setup.sh && bash swarmbox/scripts/build.sh   # swarmbox's sources: a git submodule
      - run: swarmbox/build/swarmbox test scenarios/ --junit report.xml --out failures
      - if: always()
        uses: actions/upload-artifact@v4
        with:
          name: scenarios
          path: |
            report.xml
            failures/
