import sys

from sipp_pomdp.cli import main

sys.exit(main())
