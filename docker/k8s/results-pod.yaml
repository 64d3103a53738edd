# A pod that mounts the sweep's results volume, to copy them out:
#   kubectl apply -f docker/k8s/results-pod.yaml
#   kubectl wait --for=condition=ready pod/swingplate-results
#   kubectl exec swingplate-results -- cat /results/sweep-100k.csv > sweep-100k.csv
#   kubectl delete -f docker/k8s/results-pod.yaml
apiVersion: v1
kind: Pod
metadata:
  name: swingplate-results
  labels:
    app.kubernetes.io/name: swingplate
    app.kubernetes.io/component: results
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
  containers:
    - name: results
      image: swingplate:0.1.0
      imagePullPolicy: IfNotPresent
      command: ["sleep", "3600"]
      resources:
        requests:
          cpu: 10m
          memory: 16Mi
        limits:
          memory: 64Mi
      securityContext:
        runAsNonRoot: true
        allowPrivilegeEscalation: false
        readOnlyRootFilesystem: true
        capabilities:
          drop: ["ALL"]
      volumeMounts:
        - name: results
          mountPath: /results
          readOnly: true
  volumes:
    - name: results
      persistentVolumeClaim:
        claimName: swingplate-results
