"""`swarmbox report`: the lab's consensus part (K4, C4, S4, P4 and the all-to-all runs) with the
students' notes, printed to a PDF and read back with poppler (pdfinfo, pdftotext, pdfimages)."""
import os
import re
import shutil
import subprocess

import pytest

from conftest import SOURCE, word_sizes, world_path

NOTES = """We compare the four graphs on N = 4 robots from one shared initial condition.

## Rate and algebraic connectivity

The complete graph agrees first and the path last, as ![](compare_disagreement.png) shows: every
measured rate matches its prediction to four digits.

## The path alone

On the path the two end robots are the last to move (![](four/3_path_P4/positions.png)).

## All-to-all

The rate grows with N: ![](a2a5/disagreement.png) against ![](a2a50/disagreement.png). <script>alert(1)</script>
"""

REPORT = """title: "Consensus over communication graphs"
authors: [Ada Lovelace, Émile Borel]
course: "Multi-robot systems, lab 2"
date: "2026-12-18"
notes: notes.md
"""


def poppler(tool):
    found = shutil.which(tool)
    if not found:
        pytest.skip(f"{tool} (Debian poppler-utils) is not installed")
    return found


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """The runs a student makes for the consensus part, with report.yaml and notes.md beside them."""
    binary = os.environ.get("SWARMBOX_BINARY", str(SOURCE / "build" / "swarmbox"))
    if not os.path.exists(binary):
        pytest.skip("no swarmbox program at " + binary)
    root = tmp_path_factory.mktemp("lab")
    subprocess.run([binary, "sweep", world_path("consensus_four_graphs.yaml"), "--out", str(root / "four"), "-q"],
                   check=True)
    for n in (5, 50, 100):
        subprocess.run([binary, "run", world_path(f"consensus_all_to_all_{n}.yaml"), "--out", str(root / f"a2a{n}"),
                        "-q"], check=True)
    (root / "report.yaml").write_text(REPORT)
    (root / "notes.md").write_text(NOTES)
    return root


def report(binary, lab, *extra, check=True):
    return subprocess.run([binary, "report", "four", "a2a5", "a2a50", "a2a100", *extra], cwd=lab,
                          capture_output=True, text=True, check=check)


def pdf_text(pdf, first=None, last=None):
    args = [poppler("pdftotext"), "-layout"]
    if first:
        args += ["-f", str(first), "-l", str(last or first)]
    return subprocess.run(args + [str(pdf), "-"], capture_output=True, text=True, check=True).stdout


def test_the_consensus_lab_prints_to_at_most_six_a4_pages_with_every_figure(binary, lab):
    if not shutil.which("chromium"):
        pytest.skip("headless Chromium (Debian chromium) prints the PDF")
    done = report(binary, lab, "--out", "./")
    pdf = lab / "BE_Consensus_LOVELACE_BOREL.pdf"  # the lab's name, from the authors
    assert pdf.exists(), done.stdout + done.stderr
    info = subprocess.run([poppler("pdfinfo"), str(pdf)], capture_output=True, text=True, check=True).stdout
    pages = int(re.search(r"Pages:\s+(\d+)", info).group(1))
    assert 2 <= pages <= 6
    assert re.search(r"Page size:\s+59[45]\.\d+ x 841\.\d+ pts \(A4\)", info)
    # every page renders (pdftoppm) and none is blank; page 1 is not half empty
    rendered = lab / "pages"
    rendered.mkdir(exist_ok=True)
    subprocess.run([poppler("pdftoppm"), "-r", "30", "-gray", str(pdf), str(rendered / "p")], check=True)
    pictures = sorted(rendered.glob("p-*.pgm"))
    assert len(pictures) == pages
    for picture in pictures:
        data = picture.read_bytes()
        width, height = map(int, data.split(b"\n")[1].split())
        ink = [b < 200 for b in data[-width * height:]]
        assert sum(ink) > 0.01 * width * height, picture.name
    first_page = pictures[0].read_bytes()
    width, height = map(int, first_page.split(b"\n")[1].split())
    rows = first_page[-width * height:]
    body = int(0.93 * height)  # the footer sits in the bottom margin (16 of 297 mm)
    lowest = max(y for y in range(body) if any(b < 200 for b in rows[y * width:(y + 1) * width]))
    assert lowest > 0.75 * height  # page 1 is filled down to its last quarter

    # every figure the folders hold, and the one of a sweep's run the notes name, numbered once each
    figures = [p for folder in ("four", "a2a5", "a2a50", "a2a100") for p in (lab / folder).glob("*.png")]
    expected = len(figures) + 1
    text = pdf_text(pdf)
    numbers = sorted({int(n) for n in re.findall(r"Figure (\d+):", text)})
    assert numbers == list(range(1, expected + 1))
    # every figure drawn again for the size it prints, as vector: no raster image in the PDF (the
    # lab's figures have no frames, filmstrips or photographs)
    listing = subprocess.run([poppler("pdfimages"), "-list", str(pdf)], capture_output=True, text=True,
                             check=True).stdout
    images = [line for line in listing.splitlines()[2:] if line.split()[2] == "image"]
    assert images == []
    assert "is the run's PNG" not in done.stderr
    # every word of it — tick labels, legends and axis titles too — at least 6 pt high (7 pt type)
    words = word_sizes(pdf)
    assert len(words) > 1000
    small = [(w, round(h, 2)) for w, h in words if h < 6.0]
    assert not small, small[:10]

    first = pdf_text(pdf, 1)
    assert "Consensus over communication graphs" in first
    assert "Ada Lovelace" in first and "Émile Borel" in first
    assert "Multi-robot systems, lab 2" in first
    # the notes, in the students' words, and their images as references to the numbered figures
    flat = " ".join(text.split())
    assert "the two end robots are the last to move" in flat
    assert re.search(r"as Figure \d+ shows", flat)
    # verdicts at four significant figures, parameters with their units, page numbers and version
    assert "0.5858" in flat and "0.585786" not in flat
    assert re.search(r"page 1 of %d" % pages, flat)
    assert "swarmbox 0." in flat
    # no machine's path anywhere: not in the text, not in the file
    for where in (str(lab), "/tmp/", "/work/", "/root/", "/home/"):
        assert where not in text
    assert str(lab).encode() not in pdf.read_bytes()


def test_the_html_report_is_one_self_contained_page_that_runs_nothing(binary, lab):
    report(binary, lab, "--out", "page.html")
    page = (lab / "page.html").read_text()
    assert page.count("<script") == 0  # the notes' <script> is shown as text
    assert "&lt;script&gt;" in page
    assert not re.search(r'src="(?!data:)', page)  # figures inlined: the page travels alone
    assert str(lab) not in page
    assert page.count("<math") >= 3  # the law and the symbols as MathML
    assert "<mfrac>" not in page or "</mfrac>" in page
    assert "λ" in page and "1/s" in page


@pytest.mark.parametrize("notes, message", [
    ("See ![](nowhere.png).\n", r"notes\.md:1:5: !\[\]\(nowhere\.png\) names no figure"),
    ("See ![](disagreement.png).\n", r"notes\.md:1:5: .*in several of the report's folders"),
    ("See ![](/etc/x.png).\n", r"must name a figure by a relative path"),
])
def test_a_note_naming_no_single_figure_is_refused_at_its_line(binary, lab, tmp_path, notes, message):
    (tmp_path / "notes.md").write_text(notes)
    (tmp_path / "r.yaml").write_text("notes: notes.md\n")
    done = report(binary, lab, "--config", str(tmp_path / "r.yaml"), "--out", str(tmp_path / "x.html"), check=False)
    assert done.returncode == 2
    assert re.search(message, done.stderr), done.stderr
    assert not (tmp_path / "x.html").exists()


def test_a_bad_report_file_names_its_line_and_key(binary, lab, tmp_path):
    (tmp_path / "r.yaml").write_text("title: x\nauthor: [A B]\n")
    done = report(binary, lab, "--config", str(tmp_path / "r.yaml"), "--out", str(tmp_path / "x.html"), check=False)
    assert done.returncode == 2
    assert "r.yaml:2:1" in done.stderr and "author" in done.stderr and "authors" in done.stderr


def test_a_worlds_report_block_heads_the_page(binary, tmp_path):
    world = (tmp_path / "w.yaml")
    world.write_text(open(world_path("consensus_graph_star.yaml")).read() +
                     "report: {title: Star lab, authors: Grace Hopper, course: MRS}\n")
    subprocess.run([binary, "run", str(world), "--out", str(tmp_path / "run"), "-q"], check=True)
    subprocess.run([binary, "report", str(tmp_path / "run"), "--out", str(tmp_path / "r.html"), "-q"], check=True)
    page = (tmp_path / "r.html").read_text()
    assert "<h1>Star lab</h1>" in page and "Grace Hopper" in page
    # given a folder, the report is named as the lab asks, after the law and the author
    if shutil.which("chromium"):
        subprocess.run([binary, "report", str(tmp_path / "run"), "--out", str(tmp_path) + "/", "-q"], check=True)
        assert (tmp_path / "BE_Consensus_HOPPER.pdf").exists()


def test_a_study_over_seeds_reports_its_means_and_intervals_even_without_run_folders(binary, tmp_path):
    study = tmp_path / "study"
    subprocess.run([binary, "sweep", world_path("study_consensus_time_vs_n.yaml"), "--seeds", "1:3", "--set",
                    "time.duration=0.5", "--summary-only", "-q", "--out", str(study)], check=True)
    subprocess.run([binary, "report", str(study), "--out", str(tmp_path / "r.html"), "-q"], check=True)
    page = (tmp_path / "r.html").read_text()
    assert "mean [95% interval] over 3 seeds" in page
    assert "robots[0].count = 5, 10, 20, 50, 100, each with 3 seeds" in page
    assert page.count("<tr>") >= 6  # a row per grid point under the header
    assert "Appendix" not in page  # no run folders: nothing more to lay out
    # the sweep's own page says what a cell holds, and links no run page it did not write
    own = (study / "report.html").read_text()
    assert "± the half-width of its 95% interval" in own
    assert 'href="report.html"' not in own and "()" not in own


def test_what_a_student_writes_cannot_run_in_the_page(binary, lab, tmp_path):
    """The heading's fields sit in the stylesheet's footer and the page; the notes may nest images."""
    (tmp_path / "notes.md").write_text("![see ![](compare_positions.png)](compare_trajectories.png) and "
                                       "[a link](javascript:alert(1))\n")
    (tmp_path / "r.yaml").write_text('title: "<b>T</b>"\ncourse: "x</style><img src=x onerror=alert(1)>"\n'
                                     'date: "2026\\"}"\nnotes: notes.md\n')
    done = report(binary, lab, "--config", str(tmp_path / "r.yaml"), "--out", str(tmp_path / "x.html"))
    page = (tmp_path / "x.html").read_text()
    assert "<img src=x" not in page and "</style><img" not in page
    assert page.count("</style>") == 1
    assert "&lt;b&gt;T&lt;/b&gt;" in page
    assert "javascript:" not in page
    assert re.search(r'<a href="#figure-\d+">Figure \d+</a>', page), done.stderr


def test_two_hundred_authors_name_a_file_the_disk_takes(binary, tmp_path):
    # before: BE_Consensus_A0_A1_…_A199.pdf is past 255 bytes: Chromium printed, then the copy failed
    if not shutil.which("chromium"):
        pytest.skip("no chromium")
    world = tmp_path / "w.yaml"
    world.write_text(open(world_path("consensus_graph_star.yaml")).read())
    subprocess.run([binary, "run", str(world), "--out", str(tmp_path / "run"), "-q", "--set", "time.duration=2"],
                   check=True)
    authors = ", ".join(f"Author Number{k}" for k in range(200))
    (tmp_path / "r.yaml").write_text(f"title: Many hands\nauthors: [{authors}]\n")
    (tmp_path / "pdf").mkdir()
    done = subprocess.run([binary, "report", str(tmp_path / "run"), "--config", str(tmp_path / "r.yaml"), "--out",
                           str(tmp_path / "pdf") + "/", "-q"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert [p.name for p in (tmp_path / "pdf").iterdir()] == ["BE_Consensus_NUMBER0_et_al.pdf"]


def test_a_statistic_over_fewer_seeds_than_ran_says_its_n(binary, tmp_path):
    # before: "Results: mean [95% interval] over 6 seeds" over the 3 seeds that converged
    (tmp_path / "w.yaml").write_text(
        "name: random radius\ntime: {dt: 0.05, duration: 2}\nphysics: euler\nrobots:\n"
        "  - {model: single_integrator, radius: 0, count: 5, position: {uniform: {min: [0, 0], max: [3, 3]}}}\n"
        "controller: {type: consensus}\nnetwork: {type: radius, rho: 0.9}\n")
    subprocess.run([binary, "sweep", str(tmp_path / "w.yaml"), "--vary", "controller.gain=1,2", "--seeds", "1:6",
                    "--summary-only", "--svg", "-q", "--out", str(tmp_path / "st")], check=True)
    stats = (tmp_path / "st" / "sweep_stats.csv").read_text().splitlines()
    header = stats[0].split(",")
    first = dict(zip(header, stats[1].split(",")))
    assert first["runs"] == "6" and int(first["time_to_consensus_n"]) < 6  # some seeds never met in 2 s
    subprocess.run([binary, "report", str(tmp_path / "st"), "--out", str(tmp_path / "r.html"), "-q"], check=True)
    page = (tmp_path / "r.html").read_text()
    assert f"(n = {first['time_to_consensus_n']} of 6)" in page
    assert "or over the n of them that reached a quantity where fewer did" in page
    # and on the figure, beside each such point
    svg = (tmp_path / "st" / "sweep.svg").read_text()
    assert f"n = {first['time_to_consensus_n']}/6" in svg
    # and the share that did reach it, in a panel of its own (its Wilson interval drawn)
    assert "share converged" in svg
    # where every seed converges there is no share to show
    subprocess.run([binary, "sweep", str(tmp_path / "w.yaml"), "--set", "network.rho=10", "--set",
                    "time.duration=10", "--vary", "controller.gain=1,2", "--seeds", "1:3", "--summary-only", "--svg",
                    "-q", "--out", str(tmp_path / "all")], check=True)
    assert "share converged" not in (tmp_path / "all" / "sweep.svg").read_text()


# Before (issue 43): notes printed $$…$$ raw, and CommonMark's escapes mangled the TeX (\| → |).
def test_notes_math_is_rendered_in_the_equations_subset(binary, lab, tmp_path):
    (tmp_path / "notes.md").write_text(
        "The rate is $k \\lambda_2$, and the disagreement falls as\n\n"
        "$$\\|p(t) - \\bar{p}\\| \\le e^{-k \\lambda_2 t} \\|p(0) - \\bar{p}\\|$$\n\n"
        "It costs $5 and $10 (no formula), a literal \\$ stays, and `$x$` is code.\n\n"
        "```\n$$not math$$\n```\n")
    (tmp_path / "r.yaml").write_text("notes: notes.md\n")
    report(binary, lab, "--config", str(tmp_path / "r.yaml"), "--out", str(tmp_path / "x.html"))
    page = (tmp_path / "x.html").read_text()
    assert page.count('<math display="inline">') >= 1 and '<math display="block">' in page
    assert "\\lambda" not in page and "$$\\|" not in page
    assert page.count("‖") >= 4  # \| is the norm's bar, kept through the Markdown parser
    assert "It costs $5 and $10 (no formula), a literal $ stays" in page
    assert "<code>$x$</code>" in page and "$$not math$$" in page

    (tmp_path / "notes.md").write_text("fine\n\nthen $\\frac{1}{$ and\n")
    done = report(binary, lab, "--config", str(tmp_path / "r.yaml"), "--out", str(tmp_path / "y.html"), check=False)
    assert done.returncode == 2
    assert re.search(r"notes\.md:3:\d+: the formula \$…\$ at notes\.md:3:6: ", done.stderr), done.stderr
    assert not (tmp_path / "y.html").exists()


# Before (issue 43): two runs of one world were two sections of one title; a sweep over whole
# controller blocks was "The law of Section 1 (…), with Laplacian: swept".
def test_each_section_has_its_own_title_and_a_swept_law_is_not_the_base_worlds(binary, tmp_path):
    base = open(world_path("consensus_graph_path.yaml")).read().split("\nsweep:")[0]
    for name in ("first", "second"):
        subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--out", str(tmp_path / name), "-q"],
                       check=True)
    swept = tmp_path / "swept.yaml"
    swept.write_text(base + "\nsweep:\n  key: controller\n  values:\n    - {type: consensus, gain: 1}\n"
                     "    - {type: consensus, gain: 2}\n  labels: [slow, fast]\n")
    subprocess.run([binary, "sweep", str(swept), "--out", str(tmp_path / "laws"), "-q"], check=True)
    subprocess.run([binary, "report", "first", "second", "laws", "--out", "r.html", "-q"], cwd=tmp_path, check=True)
    page = (tmp_path / "r.html").read_text()
    titles = re.findall(r"<h2>(\d+\. [^<]*)</h2>", page)
    assert len(titles) == 3 and len({t.split(". ", 1)[1] for t in titles}) == 3, titles
    assert "(first)" in titles[0] and "(second)" in titles[1] and "a sweep of controller" in titles[2]
    section = page[page.index(titles[2]):]
    assert "The law: swept over its runs, controller = slow, fast." in section
    assert "The law of Section" not in section[:section.index("</section>")]


# Before (issue 43): the appendix's eigenvalues were one row of up to 13 cells, running into the
# next column of the page.
def test_appendix_eigenvalues_wrap_three_to_a_row_and_numbers_never_break(binary, lab, tmp_path):
    report(binary, lab, "--out", str(tmp_path / "x.html"))
    page = (tmp_path / "x.html").read_text()
    tables = re.findall(r'<table class="data num pairs"><caption>Eigenvalues.*?</table>', page, re.S)
    assert tables
    for t in tables:
        for row in re.findall(r"<tr>(.*?)</tr>", t, re.S):
            assert row.count("<td>") <= 6, row
    assert "white-space: nowrap" in page  # the stylesheet keeps a number on one line


def test_a_run_whose_world_no_longer_gives_its_trajectory_is_printed_as_its_png_and_said_so(binary, tmp_path):
    run = tmp_path / "path"
    subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--out", str(run), "-q",
                    "--set", "time.duration=3"], check=True)
    page = tmp_path / "page.html"
    done = subprocess.run([binary, "report", str(run), "--out", str(page)], capture_output=True, text=True, check=True)
    html = page.read_text()
    assert "data:image/svg+xml" in html and "data:image/png" not in html, done.stderr
    assert "is the run's PNG" not in done.stderr
    # the trajectory edited by hand: the figures drawn again would not be of it
    csv = run / "trajectory.csv"
    lines = csv.read_text().splitlines()
    cells = lines[-1].split(",")
    cells[3] = str(float(cells[3]) + 0.5)
    csv.write_text("\n".join(lines[:-1] + [",".join(cells)]) + "\n")
    page.unlink()
    done = subprocess.run([binary, "report", str(run), "--out", str(page)], capture_output=True, text=True, check=True)
    html = page.read_text()
    assert "data:image/svg+xml" not in html and "data:image/png" in html
    assert re.search(r"note: Figure 1 \(path/trajectories\.png\) is the run's PNG: running its world again does not "
                     r"end where its trajectory does", done.stderr), done.stderr
