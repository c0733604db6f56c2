# netan: network analysis of packings. main.cpp dispatches to one file per subcommand.
gn_add_executable(netan INSTALL
  SOURCES
    main.cpp
    analyze_command.cpp
    command_options.cpp
    export_command.cpp
    file_command.cpp
    import_command.cpp
    imported_snapshot.cpp
    merge_command.cpp
    render_command.cpp
    stored_packing.cpp
    summary_command.cpp
    label_command.cpp
  DEPS gn::network gn::dem gn::store gn::app Boost::program_options fmt::fmt Threads::Threads)
