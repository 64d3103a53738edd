"""Lint of every YAML file under docker/ (Kubernetes manifests and the
compose file): each parses, and the fields a working deployment needs are
present and consistent with each other and with the Dockerfile -- images,
ports, native gRPC probes, resources, non-root read-only security contexts,
the database on a volume, a drain that fits the termination grace period, a
headless Service the clients' dns:/// target names, a 100,000-point sweep
Job, the dashboard gateway beside the replicas (its target, port, probes
and Service), and compose services, volumes, networks and replica
addresses that match.
"""
import ipaddress
import re
import shlex
from pathlib import Path, PurePosixPath

import pytest
import yaml

from conftest import DOCKER

IMAGE = "swingplate:0.1.0"
API_VERSIONS = {"Deployment": "apps/v1", "Service": "v1", "Job": "batch/v1", "Pod": "v1",
                "PersistentVolumeClaim": "v1", "PodDisruptionBudget": "policy/v1"}
WORKLOADS = {"Deployment", "Job", "Pod"}
BIG_SWEEP_POINTS = 100_000
UNITS = {"Ki": 2**10, "Mi": 2**20, "Gi": 2**30, "k": 1e3, "M": 1e6, "G": 1e9, "m": 1e-3, "": 1}


def quantity(text):
    m = re.fullmatch(r"([0-9.]+)([A-Za-z]*)", str(text))
    assert m and m.group(2) in UNITS, f"not a Kubernetes quantity: {text!r}"
    return float(m.group(1)) * UNITS[m.group(2)]


def yaml_files():
    return sorted(p for p in DOCKER.rglob("*") if p.suffix in {".yaml", ".yml"})


def load(path):
    try:
        docs = [d for d in yaml.safe_load_all(path.read_text())]
    except yaml.YAMLError as e:
        pytest.fail(f"{path}: {e}")
    assert docs and all(isinstance(d, dict) for d in docs), f"{path}: every document must be a mapping"
    return docs


@pytest.fixture(scope="module")
def k8s():
    objects = []
    for path in yaml_files():
        if path.parent.name == "k8s":
            objects += [(path.name, d) for d in load(path)]
    assert objects, "no manifests in docker/k8s"
    return objects


def of_kind(k8s, kind):
    return [d for _, d in k8s if d.get("kind") == kind]


def only(k8s, kind):
    found = of_kind(k8s, kind)
    assert len(found) == 1, f"expected one {kind}, found {len(found)}"
    return found[0]


def of_component(k8s, kind, component):
    found = [d for d in of_kind(k8s, kind)
             if d.get("metadata", {}).get("labels", {}).get("app.kubernetes.io/component") == component
             or d.get("spec", {}).get("selector", {}).get("app.kubernetes.io/component") == component]
    assert len(found) == 1, f"expected one {kind} of component {component}, found {len(found)}"
    return found[0]


def server_deployment(k8s):
    return of_component(k8s, "Deployment", "server")


def grpc_service(k8s):
    return of_component(k8s, "Service", "server")


def pod_spec(obj):
    return obj["spec"] if obj["kind"] == "Pod" else obj["spec"]["template"]["spec"]


def containers(spec):
    return spec.get("initContainers", []) + spec["containers"]


def env_of(container):
    return {e["name"]: e for e in container.get("env", [])}


def dockerfile_runtime(runtime_stage):
    env = runtime_stage.env()
    return {"uid": int(runtime_stage.one("USER").rest.split(":")[0]),
            "port": int(runtime_stage.one("EXPOSE").rest),
            "env": env}


def entrypoint_variables():
    return set(re.findall(r"\$\{(SWINGPLATE_\w+)", (DOCKER / "entrypoint.sh").read_text()))


def sweep_points(words):
    """Points of a `swingplate sweep` command line (Cartesian product of its --axis flags)."""
    total = 1
    axes = [words[i + 1] for i, w in enumerate(words) if w == "--axis"]
    assert axes, "the sweep has no --axis"
    for axis in axes:
        values = axis.split("=", 1)[1]
        total *= int(values.rsplit(":", 1)[1]) if ":" in values else len(values.split(","))
    return total


# ---------------------------------------------------------------------------

def test_every_yaml_file_parses():
    files = yaml_files()
    assert {p.name for p in files} >= {"compose.yaml", "deployment.yaml", "service.yaml", "sweep-job.yaml"}
    for path in files:
        load(path)


def test_every_kubernetes_object_has_its_identity(k8s):
    for name, obj in k8s:
        kind = obj.get("kind")
        assert kind in API_VERSIONS, f"{name}: unexpected kind {kind}"
        assert obj.get("apiVersion") == API_VERSIONS[kind], f"{name}: {kind} needs apiVersion {API_VERSIONS[kind]}"
        assert obj.get("metadata", {}).get("name"), f"{name}: {kind} without metadata.name"
        assert obj["metadata"].get("labels", {}).get("app.kubernetes.io/name") == "swingplate", f"{name}: labels"


def test_every_container_has_image_resources_and_a_locked_down_security_context(k8s, runtime_stage):
    uid = dockerfile_runtime(runtime_stage)["uid"]
    claims = {d["metadata"]["name"] for d in of_kind(k8s, "PersistentVolumeClaim")}
    workloads = [d for _, d in k8s if d["kind"] in WORKLOADS]
    assert {d["kind"] for d in workloads} >= {"Deployment", "Job"}
    for obj in workloads:
        where = f"{obj['kind']} {obj['metadata']['name']}"
        spec = pod_spec(obj)
        pod_security = spec.get("securityContext", {})
        assert pod_security.get("runAsNonRoot") is True, f"{where}: runAsNonRoot"
        assert pod_security.get("runAsUser") == uid, f"{where}: runAsUser must be the image's user {uid}"
        assert pod_security.get("fsGroup") == uid, f"{where}: fsGroup {uid} (volumes writable by the user)"
        assert spec.get("automountServiceAccountToken") is False, f"{where}: no API token needed"
        volumes = {v["name"]: v for v in spec.get("volumes", [])}
        for v in volumes.values():
            if "persistentVolumeClaim" in v:
                assert v["persistentVolumeClaim"]["claimName"] in claims, f"{where}: unknown claim"
        for c in containers(spec):
            at = f"{where}, container {c.get('name')}"
            assert c.get("image") == IMAGE, f"{at}: image {c.get('image')!r}, expected {IMAGE}"
            resources = c.get("resources", {})
            for key in ("cpu", "memory"):
                assert key in resources.get("requests", {}), f"{at}: resources.requests.{key}"
            assert "memory" in resources.get("limits", {}), f"{at}: resources.limits.memory"
            assert quantity(resources["requests"]["memory"]) <= quantity(resources["limits"]["memory"]), at
            security = c.get("securityContext", {})
            assert security.get("allowPrivilegeEscalation") is False, f"{at}: allowPrivilegeEscalation: false"
            assert security.get("readOnlyRootFilesystem") is True, f"{at}: readOnlyRootFilesystem: true"
            assert security.get("runAsNonRoot", pod_security.get("runAsNonRoot")) is True, f"{at}: non-root"
            assert "ALL" in security.get("capabilities", {}).get("drop", []), f"{at}: drop ALL capabilities"
            for mount in c.get("volumeMounts", []):
                assert mount["name"] in volumes, f"{at}: mounts the undefined volume {mount['name']}"


def test_server_deployment_probes_drains_and_keeps_the_database_on_a_volume(k8s, runtime_stage):
    image = dockerfile_runtime(runtime_stage)
    deployment = server_deployment(k8s)
    assert deployment["spec"]["replicas"] >= 2, "several replicas"
    labels = deployment["spec"]["template"]["metadata"]["labels"]
    assert deployment["spec"]["selector"]["matchLabels"].items() <= labels.items()
    spec = pod_spec(deployment)
    (server,) = spec["containers"]
    ports = {p["name"]: p["containerPort"] for p in server["ports"]}
    assert ports == {"grpc": image["port"]}, f"container port must be the image's EXPOSE {image['port']}"
    for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
        assert server[probe].get("grpc", {}).get("port") == image["port"], f"{probe}: native gRPC probe"
    env = env_of(server)
    unknown = {n for n in env if n.startswith("SWINGPLATE_")} - entrypoint_variables()
    assert not unknown, f"settings the entrypoint does not read: {unknown}"
    threads = env["SWINGPLATE_THREADS"]["valueFrom"]["resourceFieldRef"]
    assert threads["resource"] == "limits.cpu" and threads["containerName"] == server["name"], \
        "worker threads must follow the CPU limit (the node's core count is not the pod's)"
    resources = server["resources"]
    assert quantity(resources["requests"]["cpu"]) == quantity(resources["limits"]["cpu"]), "Guaranteed CPU"
    mounts = {m["mountPath"]: m["name"] for m in server["volumeMounts"]}
    db = env.get("SWINGPLATE_DB", {}).get("value", image["env"]["SWINGPLATE_DB"])
    assert str(PurePosixPath(db).parent) in mounts, f"the database {db} must be on a volume"
    assert "/tmp" in mounts, "a writable /tmp with the read-only root filesystem"
    # Drain: preStop, then SIGTERM: NOT_SERVING for the delay, grace for calls.
    pre_stop = server["lifecycle"]["preStop"]["exec"]["command"]
    assert pre_stop[0] == "sleep", pre_stop
    drain = float(pre_stop[1]) + float(env["SWINGPLATE_DRAIN_DELAY_S"]["value"]) + float(
        env["SWINGPLATE_GRACE_S"]["value"])
    assert spec["terminationGracePeriodSeconds"] > drain, \
        f"terminationGracePeriodSeconds must exceed preStop + drain delay + grace = {drain} s"


def test_server_job_store_quotas_fit_the_database_volume(k8s):
    spec = pod_spec(server_deployment(k8s))
    (server,) = spec["containers"]
    words = server.get("command", []) + server.get("args", [])
    flags = {w: int(words[i + 1]) for i, w in enumerate(words)
             if w in {"--max-stored-job-bytes", "--max-job-bytes", "--job-retention-bytes"}}
    assert len(flags) == 3, f"the job store's quotas must be set for the volume: {words}"
    db = env_of(server).get("SWINGPLATE_DB", {}).get("value", "/var/lib/swingplate/jobs.sqlite")
    (mount,) = [m for m in server["volumeMounts"] if m["mountPath"] == str(PurePosixPath(db).parent)]
    (volume,) = [v for v in spec["volumes"] if v["name"] == mount["name"]]
    size = quantity(volume["emptyDir"]["sizeLimit"])
    # The quota counts stored messages; pages, indexes and the WAL take more.
    assert flags["--max-stored-job-bytes"] * 1.25 <= size, "the volume would fill before the quota"
    assert flags["--max-job-bytes"] <= flags["--max-stored-job-bytes"]
    assert flags["--job-retention-bytes"] < flags["--max-stored-job-bytes"], \
        "retention must free room before the total quota refuses new jobs"


def test_server_reads_its_token_file_from_a_secret_and_never_runs_unauthenticated(k8s):
    spec = pod_spec(server_deployment(k8s))
    (server,) = spec["containers"]
    env = env_of(server)
    words = server.get("command", []) + server.get("args", [])
    assert "SWINGPLATE_ALLOW_UNAUTHENTICATED" not in env and "--allow-unauthenticated" not in words
    token_file = PurePosixPath(env["SWINGPLATE_TOKEN_FILE"]["value"])
    (mount,) = [m for m in server["volumeMounts"] if token_file.parent == PurePosixPath(m["mountPath"])]
    assert mount.get("readOnly") is True
    (volume,) = [v for v in spec["volumes"] if v["name"] == mount["name"]]
    secret = volume["secret"]
    assert secret.get("optional") is not True, "no pod may start without its tokens"
    assert [i["path"] for i in secret["items"]] == [token_file.name]
    assert secret["defaultMode"] & 0o007 == 0, "not readable by other users"
    # The server's user reads it through the pod's fsGroup.
    assert spec["securityContext"]["fsGroup"] == spec["securityContext"]["runAsGroup"]
    assert secret["defaultMode"] & 0o040


def test_sweep_job_authenticates_with_a_token_from_a_secret(k8s):
    for c in containers(pod_spec(only(k8s, "Job"))):
        ref = env_of(c)["SWINGPLATE_TOKEN"]["valueFrom"]["secretKeyRef"]
        assert ref["name"] and ref["key"] and ref.get("optional") is not True, c["name"]


def test_compose_servers_are_unauthenticated_only_explicitly_and_on_loopback(compose):
    for name, s in compose["services"].items():
        if runs_server(s):
            assert s["environment"].get("SWINGPLATE_ALLOW_UNAUTHENTICATED") == "1", name
            for mapping in s.get("ports", []):
                assert mapping.startswith("127.0.0.1:"), f"{name}: unauthenticated, so loopback only"


def test_service_is_headless_and_selects_the_servers(k8s):
    service = grpc_service(k8s)
    assert service["spec"].get("clusterIP") == "None", "headless (clients balance over the pods themselves)"
    deployment = server_deployment(k8s)
    labels = deployment["spec"]["template"]["metadata"]["labels"]
    assert service["spec"]["selector"].items() <= labels.items(), "the Service must select the server pods"
    (server,) = pod_spec(deployment)["containers"]
    container_ports = {p["name"]: p["containerPort"] for p in server["ports"]}
    for port in service["spec"]["ports"]:
        target = port["targetPort"]
        assert target in container_ports or target in container_ports.values(), f"targetPort {target}"
        # Headless: clients connect to the pod IPs at `port` directly.
        assert port["port"] == container_ports.get(target, target), "port must equal the container port"


def headless_target(service):
    port = service["spec"]["ports"][0]["port"]
    return f"dns:///{service['metadata']['name']}.$(POD_NAMESPACE).svc.cluster.local:{port}"


def test_sweep_job_runs_100000_points_over_the_headless_service(k8s):
    service = grpc_service(k8s)
    job = only(k8s, "Job")
    spec = pod_spec(job)
    assert spec["restartPolicy"] in {"Never", "OnFailure"}
    expected = headless_target(service)
    for c in containers(spec):
        env = c.get("env", [])
        names = [e["name"] for e in env]
        assert names.index("POD_NAMESPACE") < names.index("SWINGPLATE_TARGET"), "defined before use"
        assert env_of(c)["POD_NAMESPACE"]["valueFrom"]["fieldRef"]["fieldPath"] == "metadata.namespace"
        assert env_of(c)["SWINGPLATE_TARGET"]["value"] == expected
    (wait,) = spec["initContainers"]
    assert wait["command"][0] == "swingplate" and "health" in wait["command"] and "--wait" in wait["command"]
    (sweep,) = spec["containers"]
    words = shlex.split(" ".join(sweep.get("command", []) + sweep.get("args", [])))
    assert words[words.index("swingplate") + 1] == "sweep"
    assert sweep_points(words) == BIG_SWEEP_POINTS
    output = words[words.index("--output") + 1]
    mounts = [m["mountPath"] for m in sweep["volumeMounts"]]
    assert any(output.startswith(m + "/") for m in mounts), f"{output} must be on a volume"
    # The results pod mounts the same claim.
    claim = {v["name"]: v for v in spec["volumes"]}["results"]["persistentVolumeClaim"]["claimName"]
    reader = only(k8s, "Pod")
    assert [v["persistentVolumeClaim"]["claimName"] for v in reader["spec"]["volumes"]] == [claim]


def flag(words, name):
    assert name in words, f"{name} missing from {words}"
    return words[words.index(name) + 1]


def test_dashboard_runs_beside_the_replicas_over_the_headless_service(k8s):
    deployment = of_component(k8s, "Deployment", "dashboard")
    spec = pod_spec(deployment)
    (gateway,) = spec["containers"]
    words = gateway["command"] + gateway.get("args", [])
    assert words[0] == "swingplate-dashboard"
    # Round robin over every ready replica, like the clients.
    assert flag(words, "--target") == headless_target(grpc_service(k8s))
    names = [e["name"] for e in gateway["env"]]
    assert names.index("POD_NAMESPACE") == 0, "defined before the command uses it"
    assert env_of(gateway)["POD_NAMESPACE"]["valueFrom"]["fieldRef"]["fieldPath"] == "metadata.namespace"
    token = env_of(gateway).get("SWINGPLATE_TOKEN", {}).get("valueFrom", {}).get("secretKeyRef", {})
    assert token.get("optional") is True, "the token Secret is optional (pages may send their own)"
    # It listens on every interface of the pod, on its container port; the probes
    # pass its Host check (localhost) and ask its own status page.
    listen = flag(words, "--listen")
    ports = {p["name"]: p["containerPort"] for p in gateway["ports"]}
    assert listen == f"0.0.0.0:{ports['http']}"
    for probe in ("readinessProbe", "livenessProbe"):
        get = gateway[probe]["httpGet"]
        assert get["port"] == ports["http"] and get["path"] == "/api/gateway", probe
        assert {"name": "Host", "value": "localhost"} in get["httpHeaders"], probe
    service = of_component(k8s, "Service", "dashboard")
    labels = deployment["spec"]["template"]["metadata"]["labels"]
    assert service["spec"]["selector"].items() <= labels.items()
    assert service["spec"].get("clusterIP") != "None", "one gateway address for port-forward or an ingress"
    (port,) = service["spec"]["ports"]
    assert port["targetPort"] in ports or port["targetPort"] in ports.values()


# ---------------------------------------------------------------------------
# compose

def interpolate(text, env=None):
    """Compose variable interpolation (${VAR}, ${VAR:-default}, $$) with an empty environment."""
    env = env or {}

    def value(m):
        if m.group(0) == "$$":
            return "$"
        return env.get(m.group(1)) or (m.group(3) or "")
    return re.sub(r"\$\$|\$\{(\w+)(:-([^}]*))?\}", value, text)


@pytest.fixture(scope="module")
def compose():
    load(DOCKER / "compose.yaml")  # parses as written, anchors and all
    return yaml.safe_load(interpolate((DOCKER / "compose.yaml").read_text()))


DATABASE_SERVICE = "postgres"  # the PostgreSQL job store of the compose profile "postgres"


def runs_server(service):
    # The image's entrypoint with no arguments starts the server.
    return "command" not in service and service.get("image") == IMAGE


def runs_dashboard(service):
    return service.get("command", [None])[0] == "swingplate-dashboard"


def test_compose_services_images_and_builds(compose, runtime_stage):
    services = compose["services"]
    assert "server" in services and runs_server(services["server"])
    for name, s in services.items():
        if name == DATABASE_SERVICE:
            assert s.get("image", "").startswith("postgres:15"), f"{name}: PostgreSQL 15, as tested"
            continue
        assert s.get("image") == IMAGE, f"{name}: image"
        if "build" in s:
            context = (DOCKER / s["build"]["context"]).resolve()
            assert (context / s["build"]["dockerfile"]).resolve() == (DOCKER / "Dockerfile").resolve(), name
        assert s.get("read_only") is True and "/tmp" in s.get("tmpfs", []), f"{name}: read-only like in Kubernetes"
        for variable in s.get("environment", {}):
            if variable.startswith("SWINGPLATE_") and variable != "SWINGPLATE_TARGET":
                assert variable in entrypoint_variables(), f"{name}: the entrypoint does not read {variable}"
    image = dockerfile_runtime(runtime_stage)
    db_dir = str(PurePosixPath(image["env"]["SWINGPLATE_DB"]).parent)
    for name, s in services.items():
        if runs_server(s):
            env = s.get("environment", {})
            drain = float(env.get("SWINGPLATE_GRACE_S", image["env"]["SWINGPLATE_GRACE_S"])) + float(
                env.get("SWINGPLATE_DRAIN_DELAY_S", image["env"]["SWINGPLATE_DRAIN_DELAY_S"]))
            grace = s.get("stop_grace_period", "10s")
            assert grace.endswith("s") and float(grace[:-1]) > drain, f"{name}: stop_grace_period <= {drain} s"
            if env.get("SWINGPLATE_DB", "").startswith("postgresql://"):
                assert "@" + DATABASE_SERVICE + ":" in env["SWINGPLATE_DB"], f"{name}: the compose database"
                assert ":" not in env["SWINGPLATE_DB"].split("//")[1].split("@")[0], \
                    f"{name}: no password in the URI"
                assert s["depends_on"][DATABASE_SERVICE]["condition"] == "service_healthy", name
                continue
            assert any(v.split(":")[1] == db_dir for v in s.get("volumes", [])), f"{name}: database volume"


def test_compose_volumes_are_declared_used_and_one_per_server(compose):
    declared = set(compose.get("volumes", {}))
    used = {}
    for name, s in compose["services"].items():
        for v in s.get("volumes", []):
            source = v.split(":")[0]
            if not source.startswith((".", "/")):
                assert source in declared, f"{name}: volume {source} is not declared"
                assert source not in used, f"{name} and {used.get(source)} share {source} (one database each)"
                used[source] = name
    assert declared == set(used), f"declared but unused volumes: {declared - set(used)}"


def test_compose_scale_profile_sweeps_over_every_replica(compose, runtime_stage):
    port = dockerfile_runtime(runtime_stage)["port"]
    services = compose["services"]
    scale = {n: s for n, s in services.items() if "scale" in s.get("profiles", [])}
    replicas = {n: s for n, s in scale.items() if runs_server(s)}
    clients = {n: s for n, s in scale.items() if not runs_server(s) and not runs_dashboard(s)}
    assert len(replicas) >= 2 and len(clients) == 1, f"replicas {list(replicas)}, clients {list(clients)}"
    networks = compose["networks"]
    (client_name, client), = clients.items()
    addresses = []
    for name, r in replicas.items():
        assert "ports" not in r, f"{name}: replicas are reached on their network, no host port needed"
        (network, settings), = r["networks"].items()
        assert network in networks and network in client["networks"], f"{name}: network {network}"
        subnet = ipaddress.ip_network(networks[network]["ipam"]["config"][0]["subnet"])
        address = ipaddress.ip_address(settings["ipv4_address"])
        assert address in subnet, f"{name}: {address} outside {subnet}"
        addresses.append(f"{address}:{port}")
        assert client["depends_on"][name]["condition"] == "service_healthy", f"{client_name} must wait for {name}"
    target = client["environment"]["SWINGPLATE_TARGET"]
    assert target.startswith("ipv4:") and sorted(target[5:].split(",")) == sorted(addresses), \
        f"{client_name}'s target {target} must list every replica {addresses}"
    # The client's command is a script the Dockerfile puts on PATH.
    installed = {Path(c.words()[-1]).name for c in runtime_stage.all("COPY")}
    assert client["command"][0] in installed, f"{client['command'][0]} is not in the image"
    assert client.get("healthcheck", {}).get("disable") is True, "the client has no server to check"


def test_compose_dashboard_balances_over_every_replica_on_loopback(compose, runtime_stage):
    port = dockerfile_runtime(runtime_stage)["port"]
    services = compose["services"]
    dashboards = {n: s for n, s in services.items() if runs_dashboard(s)}
    assert len(dashboards) == 1, list(dashboards)
    (name, dashboard), = dashboards.items()
    replicas = {n: s for n, s in services.items() if runs_server(s) and "scale" in s.get("profiles", [])}
    assert "scale" in dashboard.get("profiles", [])
    addresses = sorted(f"{r['networks']['replicas']['ipv4_address']}:{port}" for r in replicas.values())
    words = dashboard["command"]
    target = flag(words, "--target")
    assert target.startswith("ipv4:") and sorted(target[5:].split(",")) == addresses, target
    for replica in replicas:
        assert dashboard["depends_on"][replica]["condition"] == "service_healthy", f"{name} must wait for {replica}"
    listen_port = flag(words, "--listen").rsplit(":", 1)[1]
    (mapping,) = dashboard["ports"]
    host, host_port, container_port = mapping.split(":")
    assert host == "127.0.0.1", "the dashboard is published on the host's loopback only"
    assert container_port == listen_port
    assert set(dashboard["networks"]) == {"replicas"}
    assert dashboard.get("healthcheck", {}).get("disable") is True, "the image's check asks a server"
