# The heading of a lab report: swarmbox report FOLDER... --config examples/report/report.yaml
# (or keep this file as report.yaml beside the run folders). README, "A report to hand in".
title: "Consensus over communication graphs"
authors: [Ada Lovelace, Émile Borel]
course: "Multi-robot systems, lab 2"
notes: notes.md
