kecra_add_test(agent_tasks_test SOURCES tasks_test.cpp LIBS kecra_agent)
