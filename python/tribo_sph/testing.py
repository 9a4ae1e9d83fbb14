"""The runner of the package's Python unit tests (unittest/test_analysis.py, test_jaeger.py,
test_thermal_pt.py): runs the TestCase classes of the calling module, prints 'N passed, N
failed' and returns the exit status (non-zero on any failure, or when nothing ran)."""
import sys
import unittest


def main(module_name):
    suite = unittest.defaultTestLoader.loadTestsFromModule(sys.modules[module_name])
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    failed = len(result.failures) + len(result.errors)
    passed = result.testsRun - failed - len(result.skipped)
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and result.testsRun > 0 else 1
