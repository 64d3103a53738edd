# swingplate-server replicas. Clients balance over them themselves (gRPC
# round robin over the headless Service's DNS records, service.yaml), so no
# proxy sits between a sweep and the solvers.
#
# Sizing (bench/deploy/sweep_throughput.py, docker/README.md): a solve is
# CPU-bound, one worker thread per core, 1.7 ms of CPU per Figure-4 scenario
# (about 600/s per core); a replica stays near 20 MiB RSS under sweeps
# (histories streamed to clients add at most a few 4 MiB messages per call).
# Requests = limits for CPU (Guaranteed QoS: the solver's speed is
# predictable), and the worker count follows the CPU limit, not the node's
# core count.
#
# Authentication (docs/security.md): the server's token file comes from the
# Secret swingplate-tokens (key: tokens, one "TOKEN PRINCIPAL [admin]" per
# line), mounted read-only and passed as --token-file by the entrypoint. The
# pods do not start without it; the server is never run unauthenticated here.
#   kubectl create secret generic swingplate-tokens --from-file=tokens=./tokens
apiVersion: apps/v1
kind: Deployment
metadata:
  name: swingplate
  labels:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: server
spec:
  replicas: 3
  revisionHistoryLimit: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: swingplate
      app.kubernetes.io/component: server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: swingplate
        app.kubernetes.io/component: server
    spec:
      # preStop (5 s) + drain delay (2 s) + grace (20 s) + margin
      terminationGracePeriodSeconds: 35
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001          # the job database volume is writable by the server
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: swingplate
              app.kubernetes.io/component: server
      containers:
        - name: server
          image: swingplate:0.1.0          # push to your registry and set it here
          imagePullPolicy: IfNotPresent
          # The job store within the database volume (2Gi): all jobs may take
          # 1.5 GB (SQLite's pages and WAL need the rest), one job 1 GB, and
          # finished jobs beyond 1 GB are removed, the earliest first.
          # Memory (docker/README.md, Sizing): 2 workers x 0.61 GB at the
          # default --max-samples-per-call plus 16 streams x 10 queued
          # messages x 4 MiB fit the 2Gi limit below.
          args: ["--max-stored-job-bytes", "1500000000", "--max-job-bytes", "1000000000",
                 "--job-retention-bytes", "1000000000", "--max-concurrent-streams", "16"]
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
          env:
            - name: SWINGPLATE_PORT
              value: "50051"
            - name: SWINGPLATE_DB
              value: /var/lib/swingplate/jobs.sqlite
            - name: SWINGPLATE_THREADS      # = the CPU limit, rounded up
              valueFrom:
                resourceFieldRef:
                  containerName: server
                  resource: limits.cpu
                  divisor: "1"
            - name: SWINGPLATE_GRACE_S
              value: "20"
            - name: SWINGPLATE_DRAIN_DELAY_S
              value: "2"
            - name: SWINGPLATE_LOG_LEVEL
              value: info
            - name: SWINGPLATE_TOKEN_FILE
              value: /etc/swingplate/tokens/tokens
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "2"
              memory: 2Gi
          # Native gRPC probes (grpc.health.v1, Kubernetes >= 1.24): the server
          # reports NOT_SERVING while it drains, so readiness drops at once.
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 1
            failureThreshold: 30
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 1
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            preStop:
              # Kubernetes removes the terminating pod from the Service's DNS
              # records while this runs; clients re-resolve and stop sending new
              # calls here before SIGTERM starts the server's own drain.
              exec:
                command: ["sleep", "5"]
          securityContext:
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: jobs
              mountPath: /var/lib/swingplate
            - name: tmp
              mountPath: /tmp
            - name: tokens
              mountPath: /etc/swingplate/tokens
              readOnly: true
      volumes:
        # One database per pod; it survives container restarts (kill -9,
        # OOM), so unfinished jobs resume. For jobs that must survive the pod
        # being rescheduled use a StatefulSet with a volumeClaimTemplate
        # (docker/README.md).
        - name: jobs
          emptyDir:
            sizeLimit: 2Gi
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 16Mi
        # Readable by the server's group (fsGroup) only; the server reads it
        # at start (kubectl rollout restart after rotating tokens).
        - name: tokens
          secret:
            secretName: swingplate-tokens
            defaultMode: 0440
            items:
              - key: tokens
                path: tokens
---
# Voluntary disruptions (node drains) take one replica at a time; the others
# keep serving and the clients retry the drained replica's calls on them.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: swingplate
  labels:
    app.kubernetes.io/name: swingplate
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: swingplate
      app.kubernetes.io/component: server
