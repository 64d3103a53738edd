# swingplate with Docker Compose (paths relative to this file; run from the
# repository root with `-f docker/compose.yaml`).
#
#   docker compose -f docker/compose.yaml up -d server        one server on localhost:50051
#   docker compose -f docker/compose.yaml --profile scale run --rm -T figure4 > figure4.csv
#        three replicas (each with its own job database) and the Figure 4
#        sweep spread over them by the client's round robin
#   docker compose -f docker/compose.yaml --profile scale up -d dashboard
#        the browser dashboard beside the replicas: http://localhost:8080/
#   SWINGPLATE_PG_PASSWORD=... docker compose -f docker/compose.yaml --profile postgres up -d
#        one server whose jobs live in PostgreSQL (service "postgres", data on
#        its own volume) on localhost:50052: jobs and results outlive the
#        server's container. One server per database for now (a second one
#        is refused): see docker/README.md, "Jobs in PostgreSQL".
#
# The replicas have fixed addresses on their own network so that the client's
# target can list them (ipv4:A,B,C); they also share the network alias
# "swingplate-replicas", which Docker's DNS resolves to all three, so
# dns:///swingplate-replicas:50051 works as well (as with a Kubernetes
# headless Service). Change SWINGPLATE_SUBNET (first three octets) if
# 172.30.50.0/24 is taken on your machine.

x-image: &image
  image: swingplate:0.1.0
  build:
    context: ..
    dockerfile: docker/Dockerfile
  read_only: true          # as in Kubernetes: only the volumes are writable
  tmpfs: [/tmp]

x-server: &server
  <<: *image
  init: false              # the server is process 1 and handles SIGTERM itself
  stop_signal: SIGTERM
  # > drain delay + grace (the server exits as soon as its calls are done)
  stop_grace_period: 30s
  environment:
    SWINGPLATE_GRACE_S: "20"
    SWINGPLATE_DRAIN_DELAY_S: "2"
    SWINGPLATE_LOG_LEVEL: info
    # Without authentication, on purpose: the port is published on this
    # machine's loopback only and the replicas sit on their own network. For
    # anything else mount a token file and set SWINGPLATE_TOKEN_FILE instead
    # (docs/security.md).
    SWINGPLATE_ALLOW_UNAUTHENTICATED: "1"
  restart: unless-stopped

services:
  server:
    <<: *server
    ports:
      - "127.0.0.1:50051:50051"
    volumes:
      - swingplate-jobs:/var/lib/swingplate

  replica-1:
    <<: *server
    profiles: [scale]
    volumes:
      - replica-1-jobs:/var/lib/swingplate
    networks:
      replicas:
        ipv4_address: ${SWINGPLATE_SUBNET:-172.30.50}.11
        aliases: [swingplate-replicas]

  replica-2:
    <<: *server
    profiles: [scale]
    volumes:
      - replica-2-jobs:/var/lib/swingplate
    networks:
      replicas:
        ipv4_address: ${SWINGPLATE_SUBNET:-172.30.50}.12
        aliases: [swingplate-replicas]

  replica-3:
    <<: *server
    profiles: [scale]
    volumes:
      - replica-3-jobs:/var/lib/swingplate
    networks:
      replicas:
        ipv4_address: ${SWINGPLATE_SUBNET:-172.30.50}.13
        aliases: [swingplate-replicas]

  # PostgreSQL for the job store (profile postgres). The password comes
  # from the environment of `docker compose`, never from this file.
  postgres:
    image: postgres:15-bookworm
    profiles: [postgres]
    environment:
      POSTGRES_USER: swingplate
      POSTGRES_DB: swingplate
      POSTGRES_PASSWORD: ${SWINGPLATE_PG_PASSWORD:?set SWINGPLATE_PG_PASSWORD}
    volumes:
      - postgres-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "swingplate", "-d", "swingplate"]
      interval: 2s
      retries: 30
    networks: [database]
    restart: unless-stopped

  # A server on that database (libpq reads PGPASSWORD; the URI has none, so
  # nothing secret is in its logs either way).
  server-pg:
    <<: *server
    profiles: [postgres]
    ports:
      - "127.0.0.1:50052:50051"
    environment:
      SWINGPLATE_GRACE_S: "20"
      SWINGPLATE_DRAIN_DELAY_S: "2"
      SWINGPLATE_LOG_LEVEL: info
      SWINGPLATE_ALLOW_UNAUTHENTICATED: "1"   # loopback only, as the server above
      SWINGPLATE_DB: postgresql://swingplate@postgres:5432/swingplate
      PGPASSWORD: ${SWINGPLATE_PG_PASSWORD:?set SWINGPLATE_PG_PASSWORD}
    networks: [database]
    depends_on:
      postgres: {condition: service_healthy}

  # Figure 4 (5 curves x 25 stiffnesses) across the replicas; CSV on stdout.
  figure4:
    <<: *image
    profiles: [scale]
    restart: "no"
    command: ["swingplate-figure4"]
    environment:
      SWINGPLATE_TARGET: ipv4:${SWINGPLATE_SUBNET:-172.30.50}.11:50051,${SWINGPLATE_SUBNET:-172.30.50}.12:50051,${SWINGPLATE_SUBNET:-172.30.50}.13:50051
      FIGURE4_PRESET: paper_reproduction
      FIGURE4_POINTS: "25"
      FIGURE4_PARALLEL: "6"
    healthcheck:
      disable: true        # a client, not a server
    networks: [replicas]
    depends_on:
      replica-1: {condition: service_healthy}
      replica-2: {condition: service_healthy}
      replica-3: {condition: service_healthy}

  # The browser dashboard (docs/dashboard.md), round robin over the replicas.
  dashboard:
    <<: *image
    profiles: [scale]
    command: ["swingplate-dashboard", "--listen", "0.0.0.0:8080",
              "--target", "ipv4:${SWINGPLATE_SUBNET:-172.30.50}.11:50051,${SWINGPLATE_SUBNET:-172.30.50}.12:50051,${SWINGPLATE_SUBNET:-172.30.50}.13:50051"]
    ports:
      - "127.0.0.1:8080:8080"
    healthcheck:
      disable: true        # the image's check asks a server on this container
    networks: [replicas]
    depends_on:
      replica-1: {condition: service_healthy}
      replica-2: {condition: service_healthy}
      replica-3: {condition: service_healthy}

networks:
  replicas:
    ipam:
      config:
        - subnet: ${SWINGPLATE_SUBNET:-172.30.50}.0/24
  database:

volumes:
  swingplate-jobs:
  replica-1-jobs:
  replica-2-jobs:
  replica-3-jobs:
  postgres-data:
