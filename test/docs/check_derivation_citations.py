#!/usr/bin/env python3
"""Every equation cited from docs/derivations.md exists there.

Usage: check_derivation_citations.py SOURCE_DIR

The document defines its equations by headings "### Dn. ..." (or "### Dn-Dm. ..." for a group) and
its sections by "## n. ...". In every text file of the source tree that mentions derivations.md,
each token Dn (D followed by digits: "(D24)", "D51-D60", "D16 difference 1") must name a defined
equation, and each "derivations.md section n" a defined section. The document's own references
are checked the same way, and no equation may be defined twice. Prints every dangling citation as
file:line and exits 1 if there is one.

The sources cite the repository, not documents outside it: a C++ file that names DESIGN.md or the
seed's equations or sections ("seed eq. 12", "seed section 3") is reported too.
"""
import os
import re
import sys

DOCUMENT = os.path.join("docs", "derivations.md")
TEXT_SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".c", ".py", ".sh", ".cmake", ".txt", ".md", ".yaml", ".yml",
                 ".launch", ".xml", ".lcm")
EQUATION_HEADING = re.compile(r"^### D(\d+)(?:-D(\d+))?\.")
SECTION_HEADING = re.compile(r"^## (\d+)\.")
EQUATION_TOKEN = re.compile(r"\bD(\d+)\b")
SECTION_CITATION = re.compile(r"derivations\.md,?\s+section\s+(\d+)")
OUTSIDE_CITATION = re.compile(r"DESIGN\.md|calibration-doc\.txt|\bseed (?:eq|equation|section|Table)", re.IGNORECASE)
CODE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".c")


def outside_citations(path, relative):
    if not relative.endswith(CODE_SUFFIXES):
        return []
    with open(path, encoding="utf-8", errors="replace") as f:
        return [f"{relative}:{n}: cites a document outside the repository; cite {DOCUMENT}"
                for n, line in enumerate(f, 1) if OUTSIDE_CITATION.search(line)]


def defined_numbers(document_path):
    equations, sections, problems = set(), set(), []
    with open(document_path, encoding="utf-8") as f:
        for line_number, line in enumerate(f, 1):
            heading = EQUATION_HEADING.match(line)
            if heading:
                first = int(heading.group(1))
                last = int(heading.group(2) or first)
                for n in range(first, last + 1):
                    if n in equations:
                        problems.append(f"{DOCUMENT}:{line_number}: D{n} is defined twice")
                    equations.add(n)
            section = SECTION_HEADING.match(line)
            if section:
                sections.add(int(section.group(1)))
    return equations, sections, problems


def source_files(root):
    for directory, subdirectories, files in os.walk(root):
        # Build trees (they hold copies and generated files) and version control are not sources.
        subdirectories[:] = [d for d in subdirectories
                             if not d.startswith((".", "build"))
                             and not os.path.exists(os.path.join(directory, d, "CMakeCache.txt"))]
        for name in files:
            if name.endswith(TEXT_SUFFIXES):
                yield os.path.join(directory, name)


def dangling_citations(path, relative, equations, sections):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (UnicodeDecodeError, OSError):
        return []
    if "derivations.md" not in text and relative != DOCUMENT:
        return []
    problems = []
    for line_number, line in enumerate(text.splitlines(), 1):
        if relative == DOCUMENT and EQUATION_HEADING.match(line):
            continue
        for token in EQUATION_TOKEN.finditer(line):
            if int(token.group(1)) not in equations:
                problems.append(f"{relative}:{line_number}: D{token.group(1)} is not an equation of {DOCUMENT}")
        for citation in SECTION_CITATION.finditer(line):
            if int(citation.group(1)) not in sections:
                problems.append(f"{relative}:{line_number}: section {citation.group(1)} is not a section of {DOCUMENT}")
    return problems


def main(argv):
    if len(argv) != 2:
        print("usage: check_derivation_citations.py SOURCE_DIR", file=sys.stderr)
        return 2
    root = argv[1]
    document_path = os.path.join(root, DOCUMENT)
    if not os.path.isfile(document_path):
        print(f"{document_path}: not found", file=sys.stderr)
        return 1
    equations, sections, problems = defined_numbers(document_path)
    if not equations:
        problems.append(f"{DOCUMENT}: defines no equation (headings '### Dn. ...')")
    for path in sorted(source_files(root)):
        relative = os.path.relpath(path, root)
        problems.extend(dangling_citations(path, relative, equations, sections))
        problems.extend(outside_citations(path, relative))
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s) with the citations of {DOCUMENT}")
        return 1
    print(f"every citation of {DOCUMENT} names one of its {len(equations)} equations or {len(sections)} sections")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
