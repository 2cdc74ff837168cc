# Install/uninstall package files in LAMMPS (traditional make build).
# mode = 0/1/2 for uninstall/install/update

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# arg1 = file, arg2 = file it depends on

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

# all package files: style classes and the LAMMPS-free physics they call

for file in *.cpp *.h; do
  test -f ${file} && action $file
done

# SDPH is C++17: the traditional make build must compile with -std=c++17 (or newer)

if (test $mode = 1) then
  echo "  SDPH needs C++17: make sure CCFLAGS of your machine Makefile has -std=c++17"
fi
