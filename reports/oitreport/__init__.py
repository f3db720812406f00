"""oitbench's report: Google Benchmark JSON from `oitbench bench` (and the images its
--artifacts option writes) -> report.md, report.html and charts as PNG and SVG."""
