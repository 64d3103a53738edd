# Headless Service: no virtual IP and no kube-proxy balancing (which would pin
# a long-lived HTTP/2 connection, and so a whole sweep, to one pod). Its DNS
# name resolves to the IP of every ready pod, and the client balances its
# calls over them itself:
#   swingplate --target dns:///swingplate.<namespace>.svc.cluster.local:50051 sweep ...
apiVersion: v1
kind: Service
metadata:
  name: swingplate
  labels:
    app.kubernetes.io/name: swingplate
spec:
  clusterIP: None
  # Only ready pods: a draining server (NOT_SERVING) leaves the DNS answer.
  publishNotReadyAddresses: false
  selector:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
