# syntax=docker/dockerfile:1
# The swingplate server image: `swingplate-server` (the gRPC server), the
# `swingplate` command line and the `swingplate-dashboard` browser gateway
# (docs/dashboard.md) in a small Debian 12 runtime, running as a
# non-root user with the job database on a volume.
#
#   docker build -f docker/Dockerfile -t swingplate:0.1.0 .     (from the repository root)
#
# The build stage builds the project as CI does: the project's own
# scripts/setup.sh (apt-get) and scripts/build.sh (CMake, Release, -j2; here
# without tests and benchmarks), then `cmake --install` of the programs, so
# the image cannot drift from the tested build. tests/deploy checks this.

# ---------------------------------------------------------------------------
FROM debian:bookworm AS build
# -march for the solver. Empty (the default) gives a portable baseline x86-64
# binary; the build machine's CPU must not decide where the image can run.
# (x86-64-v3 is about 10-20 % faster on CPUs with AVX2/FMA.)
ARG SWINGPLATE_ARCH=
WORKDIR /src
# setup.sh first, alone (with the npm lock it installs from), so the apt and
# npm layer is cached across source edits.
COPY scripts/setup.sh scripts/setup.sh
COPY client/dashboard/package.json client/dashboard/package-lock.json client/dashboard/
RUN bash scripts/setup.sh
COPY . .
# Out of the source tree, so a stray build/ folder in the context can never
# be picked up.
ENV BUILD_DIR=/build
RUN --mount=type=cache,target=/root/.cache/ccache bash scripts/build.sh -DSWINGPLATE_ARCH=${SWINGPLATE_ARCH} -DSWINGPLATE_BUILD_TESTS=OFF -DSWINGPLATE_BUILD_BENCHMARKS=OFF
# The programs as CMake installs them (component "programs": the server, the
# CLI, the gateway, swingplate-solve, swingplate-reproduce and its plot script).
RUN cmake --install /build --prefix /opt/swingplate --component programs

# ---------------------------------------------------------------------------
FROM debian:bookworm AS runtime
# Exactly the packages that own the shared libraries the installed programs load
# (ldd + dpkg -S; tests/deploy/test_dockerfile.py keeps this list honest),
# plus ca-certificates for the client's --tls with system roots.
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libgrpc++1.51 libgrpc29 libprotobuf32 libsqlite3-0 libabsl20220623 libcpp-httplib0.11 libbrotli1 \
      libc-ares2 libre2-9 libssl3 zlib1g libstdc++6 libgcc-s1 libc6 \
      libpq5 libgssapi-krb5-2 libkrb5-3 libk5crypto3 libkrb5support0 libcom-err2 libkeyutils1 \
      libldap-2.5-0 libsasl2-2 libgnutls30 libp11-kit0 libidn2-0 libunistring2 libtasn1-6 \
      libnettle8 libhogweed6 libgmp10 libffi8 \
      ca-certificates \
 && rm -rf /var/lib/apt/lists/*
RUN groupadd --system --gid 10001 swingplate \
 && useradd --system --uid 10001 --gid 10001 --home-dir /var/lib/swingplate --no-create-home \
      --shell /usr/sbin/nologin swingplate \
 && mkdir -p /var/lib/swingplate \
 && chown 10001:10001 /var/lib/swingplate
COPY --from=build /opt/swingplate/bin/ /usr/local/bin/
COPY --from=build /opt/swingplate/share/swingplate/ /usr/local/share/swingplate/
COPY --chmod=0755 docker/entrypoint.sh /usr/local/bin/swingplate-entrypoint
COPY --chmod=0755 docker/figure4-sweep.sh /usr/local/bin/swingplate-figure4

# The server's settings (read by swingplate-entrypoint). SWINGPLATE_THREADS=0
# means one worker per CPU the process may use (the cgroup CPU limit, e.g.
# docker run --cpus, included); in Kubernetes it is set from the container's
# CPU limit as well. Drain on SIGTERM: NOT_SERVING for the drain delay,
# then calls in progress get the grace period; 2 + 6 s fits docker stop's
# default 10 s (compose and Kubernetes give more, see docker/README.md).
ENV SWINGPLATE_PORT=50051 \
    SWINGPLATE_DB=/var/lib/swingplate/jobs.sqlite \
    SWINGPLATE_THREADS=0 \
    SWINGPLATE_GRACE_S=6 \
    SWINGPLATE_DRAIN_DELAY_S=2 \
    SWINGPLATE_LOG_LEVEL=info

USER 10001:10001
WORKDIR /var/lib/swingplate
VOLUME /var/lib/swingplate
EXPOSE 50051
STOPSIGNAL SIGTERM
# Docker wants exit 1 for unhealthy (2 is reserved); the CLI's other codes
# (4 unreachable, 5 deadline) become 1 too.
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 \
  CMD swingplate --target "127.0.0.1:${SWINGPLATE_PORT}" --timeout 3 health --quiet || exit 1
ENTRYPOINT ["swingplate-entrypoint"]
CMD []
