"""A small Dockerfile reader for the deployment tests: instructions (with
line continuations, comments and parser directives handled as Docker does),
their --flags, JSON (exec) or shell form, grouped into build stages.

Thread safety: pure functions and immutable results.
"""
from __future__ import annotations

import json
import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

_FLAG = re.compile(r"--([a-z-]+)(?:=(\S*))?$")


@dataclass
class Instruction:
    keyword: str                 # upper case: RUN, COPY, ...
    text: str                    # everything after the keyword, continuations joined
    line: int                    # 1-based line of the keyword
    flags: Dict[str, str] = field(default_factory=dict)
    rest: str = ""               # `text` without the leading --flags

    def exec_form(self) -> Optional[List[str]]:
        """The JSON array form's words, or None for the shell form."""
        if self.rest.startswith("["):
            words = json.loads(self.rest)
            if not isinstance(words, list) or not all(isinstance(w, str) for w in words):
                raise ValueError(f"line {self.line}: {self.keyword} JSON form must be an array of strings")
            return words
        return None

    def words(self) -> List[str]:
        form = self.exec_form()
        return form if form is not None else shlex.split(self.rest)


@dataclass
class Stage:
    base: str
    name: str
    instructions: List[Instruction]

    def all(self, keyword: str) -> List[Instruction]:
        return [i for i in self.instructions if i.keyword == keyword]

    def one(self, keyword: str) -> Instruction:
        found = self.all(keyword)
        if len(found) != 1:
            raise AssertionError(f"stage {self.name or self.base}: expected one {keyword}, found {len(found)}")
        return found[0]

    def env(self) -> Dict[str, str]:
        """ENV key=value pairs of this stage (the key=value form only)."""
        values: Dict[str, str] = {}
        for i in self.all("ENV"):
            for word in shlex.split(i.rest):
                if "=" not in word:
                    raise AssertionError(f"line {i.line}: use ENV key=value")
                key, value = word.split("=", 1)
                values[key] = value
        return values

    def args(self) -> Dict[str, Optional[str]]:
        values: Dict[str, Optional[str]] = {}
        for i in self.all("ARG"):
            key, eq, value = i.rest.partition("=")
            values[key.strip()] = shlex.split(value)[0] if value.strip() else ("" if eq else None)
        return values


def _split_flags(text: str):
    flags: Dict[str, str] = {}
    rest = text
    while rest.startswith("--"):
        word, _, tail = rest.partition(" ")
        m = _FLAG.match(word)
        if not m:
            break
        flags[m.group(1)] = m.group(2) if m.group(2) is not None else ""
        rest = tail.lstrip()
    return flags, rest


def parse_instructions(text: str) -> List[Instruction]:
    instructions: List[Instruction] = []
    pending: List[str] = []
    start = 0
    for number, raw in enumerate(text.splitlines(), 1):
        stripped = raw.strip()
        if stripped.startswith("#"):
            continue  # comments (and parser directives), also inside continuations
        if not stripped:
            continue  # blank lines, also inside continuations
        if not pending:
            start = number
        continued = stripped.endswith("\\")
        pending.append(stripped[:-1].rstrip() if continued else stripped)
        if continued:
            continue
        joined = " ".join(p for p in pending if p)
        pending = []
        keyword, _, rest = joined.partition(" ")
        flags, body = _split_flags(rest.strip())
        instructions.append(Instruction(keyword.upper(), rest.strip(), start, flags, body))
    if pending:
        raise ValueError("Dockerfile ends inside a line continuation")
    return instructions


def parse_stages(path: Path) -> List[Stage]:
    stages: List[Stage] = []
    for i in parse_instructions(path.read_text()):
        if i.keyword == "FROM":
            words = i.rest.split()
            name = words[2] if len(words) == 3 and words[1].lower() == "as" else ""
            if len(words) not in (1, 3):
                raise ValueError(f"line {i.line}: FROM image [AS name]")
            stages.append(Stage(words[0], name, []))
        elif not stages:
            if i.keyword != "ARG":
                raise ValueError(f"line {i.line}: {i.keyword} before the first FROM")
        else:
            stages[-1].instructions.append(i)
    return stages


def apt_install_packages(command: str) -> List[str]:
    """The package names of every `apt-get install` in a shell command."""
    packages: List[str] = []
    for part in re.split(r"&&|;|\|\|", command):
        words = shlex.split(part)
        if len(words) >= 2 and words[0] == "apt-get" and "install" in words:
            after = words[words.index("install") + 1:]
            packages += [w for w in after if not w.startswith("-")]
    return packages
