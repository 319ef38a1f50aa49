# heave: stateless, so scaling out is adding replicas (the HorizontalPodAutoscaler in hpa.yaml owns
# the replica count: no spec.replicas here, or every apply would reset it).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: heave
  labels:
    app.kubernetes.io/name: heave
    app.kubernetes.io/component: api
spec:
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: heave
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: heave
        app.kubernetes.io/component: api
    spec:
      automountServiceAccountToken: false
      # preStop (5 s, while the endpoints drop the pod) + heave's drain (at most its 10 s
      # --request-timeout, while a client is still sending a request) + margin.
      terminationGracePeriodSeconds: 20
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: heave
      containers:
        - name: heave
          # The image of docker/Dockerfile (its default command: heave serve --host 0.0.0.0, port
          # HEAVE_PORT=8080); point it at your registry with kustomize's `images:`
          # (kustomization.yaml) or `kubectl set image`.
          image: localhost/heave:latest
          imagePullPolicy: IfNotPresent
          env:
            # Requests computed at once; open connections wait in heave's connection front and hold
            # no thread (README, Service).
            - name: HEAVE_THREADS
              value: "32"
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 2
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          lifecycle:
            # Keeps serving while the Service's endpoints and the proxies drop the pod; SIGTERM
            # comes after it.
            preStop:
              exec:
                command: ["sleep", "5"]
          resources:
            # The HorizontalPodAutoscaler's target is relative to the CPU request.
            requests:
              cpu: 250m
              memory: 64Mi
            limits:
              cpu: "1"
              memory: 256Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
