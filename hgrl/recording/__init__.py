"""Episode recordings: the observer (`recorder`), the rerun output (`rerun_log`), the MCAP
trace writer (`trace_writer`) and reader (`trace_reader`)."""
