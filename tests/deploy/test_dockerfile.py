"""docker/Dockerfile, checked without a container engine:
- the build stage runs exactly the project's own setup and build commands
  (those of scripts/test.sh, i.e. CI), with only -DSWINGPLATE_ARCH and tests
  and benchmarks off added, then `cmake --install` of the programs;
- the runtime stage copies exactly that install; `cmake --install` of this
  build installs the expected programs, and the runtime packages provide
  every shared library they load (ldd, dpkg -L), and nothing unneeded;
- non-root user, volume for the job database, EXPOSE, HEALTHCHECK with the
  CLI's health command, STOPSIGNAL, a drain that fits docker stop's timeout;
- every file it copies exists and is not excluded from the build context.
"""
import fnmatch
import os
import re
import shlex
import subprocess
from pathlib import Path, PurePosixPath

import pytest

from conftest import DOCKER, REPO
from dockerfile_model import apt_install_packages

# Packages in the runtime stage that provide no shared library, and why.
NON_LIBRARY_PACKAGES = {"ca-certificates": "root certificates for the client's --tls"}
# What the image holds: the server, the command line, the dashboard gateway,
# the local solve and reproduce tools (cmake --install, component programs).
BINARIES = ("swingplate-server", "swingplate", "swingplate-dashboard", "swingplate-solve",
            "swingplate-reproduce")
INSTALL_PREFIX = "/opt/swingplate"
BUILD_OPTIONS = "-DSWINGPLATE_BUILD_TESTS=OFF -DSWINGPLATE_BUILD_BENCHMARKS=OFF"
DOCKER_STOP_TIMEOUT_S = 10  # docker stop / compose default before SIGKILL
ARCH_ARG = "-DSWINGPLATE_ARCH=${SWINGPLATE_ARCH}"


def ci_commands():
    """The setup and build commands CI runs (scripts/test.sh, called by .ci/run)."""
    lines = (REPO / "scripts" / "test.sh").read_text().splitlines()
    commands = [line.strip() for line in lines if re.match(r"\s*bash scripts/(setup|build)\.sh\b", line)]
    assert commands == ["bash scripts/setup.sh", "bash scripts/build.sh"], (
        f"scripts/test.sh changed its setup/build commands: {commands}; update the Dockerfile and this test")
    return commands


def setup_packages():
    text = (REPO / "scripts" / "setup.sh").read_text()
    m = re.search(r"PACKAGES=\((.*?)\)", text, re.S)
    assert m, "scripts/setup.sh: PACKAGES=( ... ) not found"
    return set(m.group(1).split())


def test_build_stage_runs_exactly_the_project_setup_and_build(build_stage):
    assert build_stage.base == "debian:bookworm"
    runs = build_stage.all("RUN")
    commands = [r.rest for r in runs]
    setup, build = ci_commands()
    build_dir = build_stage.env().get("BUILD_DIR")
    install = f"cmake --install {build_dir} --prefix {INSTALL_PREFIX} --component programs"
    expected = [setup, f"{build} {ARCH_ARG} {BUILD_OPTIONS}", install]
    assert commands == expected, f"the build stage must run exactly {expected}, not {commands}"
    for r in runs:  # only a cache mount for ccache is allowed on top
        assert set(r.flags) <= {"mount"} and (not r.flags or r.flags["mount"].startswith("type=cache,")), r.text
    # The ARG is the portable baseline by default, and the top-level CMakeLists knows it.
    assert build_stage.args().get("SWINGPLATE_ARCH") == "", "ARG SWINGPLATE_ARCH= (empty default) expected"
    assert "SWINGPLATE_ARCH" in (REPO / "CMakeLists.txt").read_text()


def test_build_stage_has_the_sources_before_each_command(build_stage):
    seen = set()
    for i in build_stage.instructions:
        if i.keyword == "COPY":
            seen.update(i.words()[:-1])
        if i.keyword == "RUN":
            script = shlex.split(i.rest)[1]
            assert script in seen or "." in seen, f"line {i.line}: {script} is not copied before it runs"
    assert "." in seen, "the build stage must COPY the whole context"
    assert build_stage.one("WORKDIR").rest == "/src"


def test_runtime_stage_installs_only_runtime_packages(runtime_stage):
    assert runtime_stage.base == "debian:bookworm"
    installs = [r for r in runtime_stage.all("RUN") if "apt-get" in r.rest]
    assert len(installs) == 1, "one apt-get RUN in the runtime stage"
    command = installs[0].rest
    packages = apt_install_packages(command)
    assert packages, "no packages installed in the runtime stage"
    assert "--no-install-recommends" in command
    assert "rm -rf /var/lib/apt/lists/*" in command, "apt lists must not stay in the image"
    dev = [p for p in packages if p.endswith("-dev") or p in {"build-essential", "cmake", "ninja-build", "git"}]
    assert not dev, f"build-time packages in the runtime stage: {dev}"
    overlap = setup_packages() & set(packages)
    assert not overlap, f"packages of scripts/setup.sh (build/test) in the runtime stage: {overlap}"


def test_runtime_packages_are_debian_12_packages(runtime_stage):
    install = next(r.rest for r in runtime_stage.all("RUN") if "apt-get" in r.rest)
    unknown = []
    for p in apt_install_packages(install):
        installed = subprocess.run(["dpkg-query", "-W", "-f=${Status}", p], capture_output=True, text=True)
        if "install ok installed" in installed.stdout:
            continue
        if subprocess.run(["apt-cache", "show", p], capture_output=True).returncode != 0:
            unknown.append(p)
    if unknown and not subprocess.run(["apt-cache", "pkgnames"], capture_output=True, text=True).stdout:
        pytest.skip(f"apt has no package lists here (run apt-get update) to look up {unknown}")
    assert not unknown, f"not Debian 12 packages (neither installed nor known to apt): {unknown}"


def runtime_copies(stage):
    """{destination: source} of the COPY --from=build lines."""
    copies = {}
    for c in stage.all("COPY"):
        if c.flags.get("from") == "build":
            source, destination = c.words()
            copies[destination] = source
    return copies


def test_runtime_stage_copies_the_install(runtime_stage):
    copies = runtime_copies(runtime_stage)
    assert copies == {"/usr/local/bin/": f"{INSTALL_PREFIX}/bin/",
                      "/usr/local/share/swingplate/": f"{INSTALL_PREFIX}/share/swingplate/"}, copies


@pytest.fixture(scope="session")
def installed_programs(tmp_path_factory):
    """The programs `cmake --install` puts into the image, from this build."""
    build_dir = os.environ.get("SWINGPLATE_BUILD_DIR", "")
    if not build_dir or not (Path(build_dir) / "cmake_install.cmake").exists():
        pytest.skip(f"no CMake build tree ($SWINGPLATE_BUILD_DIR={build_dir!r})")
    prefix = tmp_path_factory.mktemp("install")
    subprocess.run(["cmake", "--install", build_dir, "--prefix", str(prefix), "--component", "programs"],
                   check=True, capture_output=True)
    return prefix


def test_the_install_holds_the_programs_and_the_plot_script(installed_programs):
    installed = sorted(p.name for p in (installed_programs / "bin").iterdir())
    assert installed == sorted(BINARIES), installed
    assert (installed_programs / "share" / "swingplate" / "plot_figure4.py").exists()
    assert not (installed_programs / "lib").exists(), "the programs component installs no libraries"


def test_runtime_stage_runs_as_a_non_root_user_with_a_database_volume(runtime_stage):
    user = runtime_stage.one("USER").rest
    assert user.split(":")[0] not in {"root", "0"}, user
    env = runtime_stage.env()
    volume = runtime_stage.one("VOLUME")
    volumes = volume.exec_form() or volume.rest.split()
    db_dir = str(PurePosixPath(env["SWINGPLATE_DB"]).parent)
    assert volumes == [db_dir], f"VOLUME {volumes} must be the database folder {db_dir}"
    assert runtime_stage.one("WORKDIR").rest == db_dir  # SQLite's fallback temp dir is writable
    # The user and its volume folder are made in the image, before USER switches.
    setup = " ".join(r.rest for r in runtime_stage.all("RUN"))
    uid = user.split(":")[0]
    assert f"--uid {uid}" in setup, f"no user with uid {uid} is created"
    assert re.search(rf"mkdir -p {db_dir}\b.*chown {uid}:\S+ {db_dir}\b", setup), f"{db_dir} must belong to {uid}"


def test_runtime_stage_exposes_checks_health_and_drains(runtime_stage):
    env = runtime_stage.env()
    port = env["SWINGPLATE_PORT"]
    assert runtime_stage.one("EXPOSE").rest == port
    assert runtime_stage.one("STOPSIGNAL").rest == "SIGTERM"
    health = runtime_stage.one("HEALTHCHECK")
    command = health.rest
    assert command.startswith("CMD "), command
    words = shlex.split(command[4:])
    assert words[0] == "swingplate" and "health" in words, f"HEALTHCHECK must use the CLI's health command: {words}"
    assert "${SWINGPLATE_PORT}" in command, "the health check must follow SWINGPLATE_PORT"
    assert command.rstrip().endswith("|| exit 1"), "docker reserves exit code 2; map failures to 1"
    for flag in ("interval", "timeout", "start-period", "retries"):
        assert flag in health.flags, f"HEALTHCHECK --{flag}"
    # The whole drain (NOT_SERVING for the delay, then the grace for calls in
    # progress) must end before docker stop's SIGKILL.
    drain = float(env["SWINGPLATE_DRAIN_DELAY_S"]) + float(env["SWINGPLATE_GRACE_S"])
    assert 0 < drain < DOCKER_STOP_TIMEOUT_S, f"drain {drain} s does not fit docker stop's {DOCKER_STOP_TIMEOUT_S} s"


def test_entrypoint_runs_the_server_as_process_one(runtime_stage):
    entrypoint = runtime_stage.one("ENTRYPOINT").exec_form()
    assert entrypoint == ["swingplate-entrypoint"], "ENTRYPOINT must be the exec form (no sh in between)"
    copied = {c.words()[-1]: c.words()[0] for c in runtime_stage.all("COPY") if "from" not in c.flags}
    script = copied.get("/usr/local/bin/swingplate-entrypoint")
    assert script == "docker/entrypoint.sh"
    text = (REPO / script).read_text()
    assert "exec swingplate-server" in text, "the entrypoint must exec the server (so it gets SIGTERM)"
    for name in ("SWINGPLATE_PORT", "SWINGPLATE_DB", "SWINGPLATE_THREADS", "SWINGPLATE_GRACE_S",
                 "SWINGPLATE_DRAIN_DELAY_S", "SWINGPLATE_LOG_LEVEL"):
        assert name in runtime_stage.env() and "${" + name in text, f"{name}: set in ENV and read by the entrypoint"


def context_excluded(path, patterns):
    parts = PurePosixPath(path).parts
    for pattern in patterns:
        for i in range(1, len(parts) + 1):
            if fnmatch.fnmatch("/".join(parts[:i]), pattern.replace("**/", "*")):
                return True
    return False


def test_every_copied_file_is_in_the_build_context(stages):
    patterns = [line.strip() for line in (DOCKER / "Dockerfile.dockerignore").read_text().splitlines()
                if line.strip() and not line.startswith("#")]
    for excluded in ("build", "build-deploy/CMakeCache.txt", ".git"):
        assert context_excluded(excluded, patterns), f"{excluded} must stay out of the build context"
    for stage in stages.values():
        for c in stage.all("COPY"):
            if "from" in c.flags:
                continue
            for source in c.words()[:-1]:
                assert (REPO / source).exists(), f"line {c.line}: {source} does not exist"
                if source != ".":
                    assert not context_excluded(source, patterns), f"line {c.line}: {source} is excluded"
                if c.words()[-1].startswith("/usr/local/bin/"):
                    assert c.flags.get("chmod") == "0755", f"line {c.line}: {source} must be executable"
                    subprocess.run(["sh", "-n", str(REPO / source)], check=True)


# ---------------------------------------------------------------------------
# Shared libraries: ldd of the built binaries against the runtime packages.

def ldd_libraries(binary):
    out = subprocess.run(["ldd", binary], check=True, capture_output=True, text=True).stdout
    libraries = {}
    for line in out.splitlines():
        line = line.strip()
        if "not found" in line:
            pytest.fail(f"{binary}: {line}")
        m = re.match(r"(\S+) => (\S+) \(", line) or re.match(r"(/\S+) \(", line)
        if m:
            libraries[m.group(1)] = m.group(m.lastindex)
    return libraries


def package_files(package):
    """Real paths of the files of an installed package (None if not installed)."""
    result = subprocess.run(["dpkg", "-L", package], capture_output=True, text=True)
    if result.returncode != 0:
        return None
    return {os.path.realpath(p) for p in result.stdout.splitlines() if p.startswith("/")}


def test_runtime_packages_provide_every_library_the_binaries_load(runtime_stage, installed_programs):
    release = Path("/etc/debian_version").read_text().strip()
    if not release.startswith("12"):
        pytest.skip(f"this machine runs Debian {release}; the image is Debian 12 (package names differ)")
    install = next(r.rest for r in runtime_stage.all("RUN") if "apt-get" in r.rest)
    packages = apt_install_packages(install)
    files = {}
    for p in packages:
        listed = package_files(p)
        if listed is None and p not in NON_LIBRARY_PACKAGES:
            pytest.fail(f"runtime package {p} is not installed here, so the binaries built here do not use it")
        files[p] = listed or set()
    used = set()
    for binary in sorted(str(p) for p in (installed_programs / "bin").iterdir()):
        for soname, path in ldd_libraries(binary).items():
            real = os.path.realpath(path)
            owners = [p for p, f in files.items() if real in f]
            if not owners:
                owner = subprocess.run(["dpkg", "-S", path, real], capture_output=True,
                                       text=True).stdout.split(":")[0]
                pytest.fail(f"{Path(binary).name} loads {soname} ({real}) from package {owner or '?'}, "
                            f"which the runtime stage does not install")
            used.update(owners)
    unused = set(packages) - used - set(NON_LIBRARY_PACKAGES)
    assert not unused, f"runtime packages no binary needs: {sorted(unused)}"
