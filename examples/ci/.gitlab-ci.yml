# GitLab CI: every scenario under scenarios/, a JUnit report for the merge request's test tab, and
# the failing scenarios' outputs (figures, report.html) as an artifact.
scenarios:
  image: debian:12
  script:
    - bash swarmbox/scripts/setup.sh && bash swarmbox/scripts/build.sh   # swarmbox's sources: a git submodule
    - swarmbox/build/swarmbox test scenarios/ --junit report.xml --out failures
  artifacts:
    when: always
    reports:
      junit: report.xml
    paths:
      - failures/
