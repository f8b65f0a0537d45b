name: verify

# Every push and pull request: the harness's tests, then the whole claim library.
# The HTML and JSON reports and the JUnit XML are uploaded as artifacts, failing
# claims are annotated on the pull request, and on main the HTML report is
# published to GitHub Pages.

on:
  push:
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

# Concurrency is per job, not per workflow: a newer push cancels the older run's checks, but never
# a Pages deployment in progress (one that is cancelled half-way can leave the site broken).
jobs:
  verify:
    concurrency:
      group: verify-${{ github.ref }}
      cancel-in-progress: true
    runs-on: ubuntu-latest
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip

      - name: Install Maxima, the second backend (and Chromium for the page's browser test)
        run: bash .ci/system-packages maxima chromium

      - name: Install claimcheck
        run: pip install -e '.[test,lint]'

      - name: Test the harness
        run: python -m pytest -n 2 --junitxml=reports/junit-harness.xml

      # The verdict cache: a run saves it under a key of its own commit, and the next run restores the newest one
      # made by the same harness (claimcheck's own key then reuses only the claims that did not change). Any change
      # to the harness, the kinds or the dependencies starts cold.
      - name: Restore the verdict cache
        uses: actions/cache@v4
        with:
          path: .claimcheck_cache
          key: claimcheck-${{ runner.os }}-${{ hashFiles('harness/**', 'checks/**', 'pyproject.toml') }}-${{ github.sha }}
          restore-keys: claimcheck-${{ runner.os }}-${{ hashFiles('harness/**', 'checks/**', 'pyproject.toml') }}-

      - name: Check the library
        id: library
        run: >-
          claimcheck run problems/ --jobs 2
          --json reports/results.json
          --junit reports/junit.xml
          --html reports/html

      - name: Annotate failing claims
        if: always() && hashFiles('reports/results.json') != ''
        run: claimcheck report reports/results.json --github

      - name: Summary
        if: always() && hashFiles('reports/results.json') != ''
        run: |
          python - <<'EOF' >> "$GITHUB_STEP_SUMMARY"
          import json
          s = json.load(open("reports/results.json"))["summary"]
          print("| total | ok | mismatches | proved | numeric | refuted | conflict | inconclusive | error | errata |")
          print("|---|---|---|---|---|---|---|---|---|---|")
          keys = ["total", "ok", "mismatches", "proved", "numeric", "refuted", "conflict", "inconclusive", "error", "errata_confirmed"]
          print("| " + " | ".join(str(s[k]) for k in keys) + " |")
          rates = s.get("proof_rates") or {}
          if rates.get("claims"):
              alone = ", ".join(f"{name} alone {n}" for name, n in rates["alone"].items())
              print(f"\nProved, of the {rates['claims']} claims expected to hold with an equality: {alone}, together {rates['together']}")
          EOF

      - name: Upload the reports
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: claimcheck-reports
          path: |
            reports/results.json
            reports/junit.xml
            reports/junit-harness.xml
            reports/html/
          if-no-files-found: warn

      - name: Upload the HTML report for Pages
        if: always() && github.event_name == 'push' && github.ref == 'refs/heads/main' && hashFiles('reports/html/index.html') != ''
        uses: actions/upload-pages-artifact@v3
        with:
          path: reports/html

  pages:
    needs: verify
    if: always() && github.event_name == 'push' && github.ref == 'refs/heads/main' && needs.verify.result != 'cancelled'
    # As GitHub's Pages starter workflow: one deployment at a time, the one in progress is finished,
    # and only the newest waiting one follows it.
    concurrency:
      group: pages
      cancel-in-progress: false
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - name: Deploy to GitHub Pages
        id: deployment
        uses: actions/deploy-pages@v4
