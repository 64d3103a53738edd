# The browser dashboard (docs/dashboard.md) beside the server replicas: one
# swingplate-dashboard gateway that balances its calls over every ready
# replica itself (gRPC round robin over the headless Service, service.yaml),
# reached through a ClusterIP Service:
#   kubectl port-forward svc/swingplate-dashboard 8080:8080   then open http://localhost:8080/
# The gateway answers only Host names it knows (localhost by default, so a
# port-forward works); behind an ingress add `--allow-host <the ingress host>`.
# The gateway's bearer token for the servers (docs/security.md) comes from
# the Secret swingplate-dashboard-token (key: token; its principal is in the
# servers' token file). It is optional because pages may send their own
# token instead; without either every call is refused (UNAUTHENTICATED).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: swingplate-dashboard
  labels:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: dashboard
spec:
  replicas: 1
  revisionHistoryLimit: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: swingplate
      app.kubernetes.io/component: dashboard
  template:
    metadata:
      labels:
        app.kubernetes.io/name: swingplate
        app.kubernetes.io/component: dashboard
    spec:
      terminationGracePeriodSeconds: 10
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: dashboard
          image: swingplate:0.1.0          # the same image as the servers
          imagePullPolicy: IfNotPresent
          command:
            - swingplate-dashboard
            - --listen
            - 0.0.0.0:8080
            - --target
            - dns:///swingplate.$(POD_NAMESPACE).svc.cluster.local:50051
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          env:
            - name: POD_NAMESPACE
              valueFrom:
                fieldRef:
                  fieldPath: metadata.namespace
            - name: SWINGPLATE_TOKEN
              valueFrom:
                secretKeyRef:
                  name: swingplate-dashboard-token
                  key: token
                  optional: true
          resources:
            requests:
              cpu: 250m
              memory: 64Mi
            limits:
              memory: 256Mi
          # The gateway's own status page; Host: localhost passes its Host check.
          readinessProbe:
            httpGet:
              path: /api/gateway
              port: 8080
              httpHeaders:
                - name: Host
                  value: localhost
            periodSeconds: 10
            timeoutSeconds: 2
          livenessProbe:
            httpGet:
              path: /api/gateway
              port: 8080
              httpHeaders:
                - name: Host
                  value: localhost
            periodSeconds: 20
            timeoutSeconds: 3
          securityContext:
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
---
apiVersion: v1
kind: Service
metadata:
  name: swingplate-dashboard
  labels:
    app.kubernetes.io/name: swingplate
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: dashboard
  ports:
    - name: http
      port: 8080
      targetPort: http
      protocol: TCP
