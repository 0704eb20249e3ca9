# expect: 4:17: monitor bind address 'monitor.example' is not a numeric IPv4 or IPv6 address or localhost
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
monitor: {bind: monitor.example}
