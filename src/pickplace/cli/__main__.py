import sys

from pickplace.cli import main

sys.exit(main())
