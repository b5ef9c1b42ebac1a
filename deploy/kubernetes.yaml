# OrthoGait on Kubernetes, Pod Security Standards "restricted" level, with the in-memory job store:
# any replica answers POST /api/v1/analyses, so the Service balances freely (no session affinity)
# and the HorizontalPodAutoscaler adds replicas under load. A job lives in the replica that took
# it, so a poll that lands elsewhere is a 404: for the jobs API use kubernetes-redis.yaml.
# Replace REGISTRY and VERSION with the registry and the release tag of the image (Dockerfile).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: orthogait
  labels: {app: orthogait}
spec:
  replicas: 2
  selector:
    matchLabels: {app: orthogait}
  template:
    metadata:
      labels: {app: orthogait}
    spec:
      automountServiceAccountToken: false
      # Longer than --deadline-s (30 s): SIGTERM lets accepted analyses finish.
      terminationGracePeriodSeconds: 40
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: orthogait
          image: REGISTRY/orthogait:VERSION
          imagePullPolicy: IfNotPresent
          ports:
            - {containerPort: 8080, name: http}
          # The compute threads follow the CPU limit (the cgroup quota) when --threads is absent.
          resources:
            requests: {cpu: "2", memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: tmp, mountPath: /tmp}
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            failureThreshold: 3
      volumes:
        - name: tmp
          emptyDir: {sizeLimit: 16Mi}
---
apiVersion: v1
kind: Service
metadata:
  name: orthogait
  labels: {app: orthogait}
spec:
  selector: {app: orthogait}
  sessionAffinity: None
  ports:
    - {port: 80, targetPort: http, name: http}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: orthogait
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: orthogait}
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
