-- wrk script: POST the JSON file named by the environment variable HEAVE_BENCH_BODY to the URL.
local f = assert(io.open(os.getenv("HEAVE_BENCH_BODY"), "rb"))
wrk.method = "POST"
wrk.body = f:read("*a")
wrk.headers["Content-Type"] = "application/json"
f:close()
