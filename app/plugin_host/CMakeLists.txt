# app/plugin_host (in progress)
