import sys

from utak.cli import main

sys.exit(main())
