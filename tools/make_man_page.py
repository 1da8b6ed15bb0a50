#!/usr/bin/env python3
"""Writes sketchstage's man page from the program's own --help, so the page never drifts from it.

    make_man_page.py --program build/gcc-release/game/sketchstage --out sketchstage.1

Every subcommand (and theirs, like `hid decode`) gets a section: its description, usage,
positionals and options as the help gives them.
"""
import argparse
import re
import subprocess
import sys


def help_of(program, words):
    result = subprocess.run([program, *words, "--help"], capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"make_man_page: `sketchstage {' '.join(words)} --help` failed: {result.stderr.strip()}")
    return result.stdout


def parse(text):
    """Description lines, the usage line, and the entries of each section as (term, meaning)."""
    description, usage, sections, section = [], "", {}, None
    for line in text.splitlines():
        if line.startswith("Usage:"):
            usage = line[len("Usage:"):].strip()
        elif re.fullmatch(r"[A-Z][A-Za-z ]*:", line):
            section = line[:-1]
            sections[section] = []
        elif section and re.match(r"  \S", line):
            # A term, then its meaning after a run of spaces (or on the next lines, deeper in).
            term, _, meaning = line.strip().partition("  ")
            sections[section].append((term.strip(), meaning.strip()))
        elif section and line.strip() and sections[section]:
            term, meaning = sections[section][-1]
            sections[section][-1] = (term, (meaning + " " + line.strip()).strip())
        elif not section and line.strip():
            description.append(line.strip())
    return description, usage, sections


def roff(text):
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "\\&" + text if text.startswith((".", "'")) else text


def command_section(program, words, out):
    description, usage, sections = parse(help_of(program, words))
    name = " ".join(["sketchstage", *words])
    out.append(f'.SS "{roff(name)}"')
    out.append(roff(" ".join(description)))
    if usage:
        out.append(".PP")
        out.append(f".B {roff(name)}")
        # "./game/sketchstage hid decode [OPTIONS] file": what follows the command's own words.
        out.append(roff(" ".join(usage.split(" ")[1 + len(words):])))
    for title in ("Positionals", "Options"):
        for term, meaning in sections.get(title, []):
            if term.startswith("-h,--help"):
                continue
            out.append(".TP")
            out.append(f"\\fB{roff(term)}\\fR")
            out.append(roff(meaning))
    for term, _ in sections.get("Subcommands", []):
        command_section(program, [*words, term.split()[0]], out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--program", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    version = subprocess.run([args.program, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    description, _, sections = parse(help_of(args.program, []))
    summary = description[0].split(": ", 1)[-1] if description else "sketchstage"
    out = [
        f'.TH SKETCHSTAGE 1 "" "{roff(version)}" "User Commands"',
        ".SH NAME",
        f"sketchstage \\- {roff(summary)}",
        ".SH SYNOPSIS",
        ".B sketchstage",
        "[\\fB\\-\\-version\\fR] [\\fB\\-\\-help\\fR] \\fICOMMAND\\fR [\\fIOPTIONS\\fR]",
        ".SH DESCRIPTION",
        "Every input of a session (pen, keys, time) passes through one recorder, so that any session replays "
        "bit for bit: a journal (.ssrec) holds the inputs and the state hash of every tick, and \\fBverify\\fR "
        "replays it and names the first tick and component that differ. Each command prints its results on "
        "standard output and its faults, naming the file and the place, on standard error.",
        ".SH COMMANDS",
    ]
    for term, _ in sections.get("Subcommands", []):
        command_section(args.program, [term.split()[0]], out)
    out += [
        ".SH ENVIRONMENT",
        ".TP",
        "\\fBSKETCHSTAGE_DATA_DIR\\fR",
        "The folder of sketchstage's data (gesture set, scenes, scripts, device table) instead of "
        "\\fIshare/sketchstage\\fR beside the program.",
        ".SH FILES",
        ".TP",
        "\\fIPREFIX/share/sketchstage\\fR",
        "The presentation gesture set, the demo site, the shipped scripts and the tablet device table.",
        ".TP",
        "\\fIPREFIX/lib/sketchstage/libsketchstage_image_codec.so\\fR",
        "Image files (OpenImageIO), loaded only by the commands that read or write images.",
        ".SH EXIT STATUS",
        "0 on success, 1 for bad input or a failed check, 2 for a bad command line or a missing file.",
    ]
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
