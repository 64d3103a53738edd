# A 100,000-scenario sweep on the cluster, as a Job: one client pod runs
# `swingplate sweep` against every server replica (dns:/// + round robin over
# the headless Service), 12 calls of 200 points in flight; a call lost with a
# replica (rescheduled, drained) is retried on the others, nothing is lost or
# duplicated. Results: one CSV row per point on the PVC below; fetch them
# with results-pod.yaml (docker/README.md).
#
#   kubectl apply -f docker/k8s/sweep-job.yaml
#   kubectl logs -f job/swingplate-sweep-100k        # progress lines
#   kubectl wait --for=condition=complete --timeout=1h job/swingplate-sweep-100k
#
# The sweep: Dl = -0.1..+0.1 mm (100 values) x c = 5e7..6.5e8 N/m (1000),
# D = 0.1, paper_reproduction, one semicycle each (1.7 ms of server CPU per
# point: about 30 s on 3 replicas x 2 cores; the client needs about 0.3 ms of
# CPU per point). The client authenticates with the token in the Secret
# swingplate-client-token (key: token; docs/security.md).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: swingplate-results
  labels:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: results
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: swingplate-sweep-100k
  labels:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: sweep
spec:
  backoffLimit: 2                 # a failed attempt reruns the sweep
  activeDeadlineSeconds: 7200
  ttlSecondsAfterFinished: 604800
  template:
    metadata:
      labels:
        app.kubernetes.io/name: swingplate
        app.kubernetes.io/component: sweep
    spec:
      restartPolicy: Never
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      initContainers:
        # Until at least one replica answers SERVING.
        - name: wait-for-servers
          image: swingplate:0.1.0
          imagePullPolicy: IfNotPresent
          command: ["swingplate", "--timeout", "300", "health", "--wait"]
          env: &client-env
            - name: POD_NAMESPACE
              valueFrom:
                fieldRef:
                  fieldPath: metadata.namespace
            - name: SWINGPLATE_TARGET
              value: dns:///swingplate.$(POD_NAMESPACE).svc.cluster.local:50051
            # The client's bearer token (docs/security.md).
            - name: SWINGPLATE_TOKEN
              valueFrom:
                secretKeyRef:
                  name: swingplate-client-token
                  key: token
          resources: &client-resources
            requests:
              cpu: "1"
              memory: 256Mi
            limits:
              memory: 1Gi
          securityContext: &client-security
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
      containers:
        - name: sweep
          image: swingplate:0.1.0
          imagePullPolicy: IfNotPresent
          # Written under a temporary name and renamed at the end, so a file
          # named sweep-100k.csv is always complete.
          command: ["/bin/sh", "-c"]
          args:
            - >-
              swingplate sweep
              --preset paper_reproduction --damping 0.1
              --axis dl=-1e-4:1e-4:100 --axis stiffness=5e7:6.5e8:1000
              --parallel 12 --chunk 200 --format csv
              --output /results/sweep-100k.csv.partial
              && mv /results/sweep-100k.csv.partial /results/sweep-100k.csv
          env: *client-env
          resources: *client-resources
          securityContext: *client-security
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: swingplate-results
